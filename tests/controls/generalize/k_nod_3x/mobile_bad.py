def k_nod_3x():
    """Nods only twice (wrong count: 3x)."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
