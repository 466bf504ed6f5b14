def k_nod_3x():
    """Three nods of the head."""
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
