def k_nod_3x():
    """Three slow, deep nods with the body dipping a little each time, then standing level."""
    for i in range(3):
        set_body_pose(height=-0.05, pitch=0.35, speed_scale=0.4)
        set_body_pose(pitch=0.0, speed_scale=0.4)
    stand()
