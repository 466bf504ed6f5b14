def k_nod_3x():
    """Three body nods."""
    for i in range(3):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
