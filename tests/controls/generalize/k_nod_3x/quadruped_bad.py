def k_nod_3x():
    """Nods four times (wrong count: 3x)."""
    for i in range(4):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
