def d_nod_three_then_once_more(nods: int = 4):
    """Four body nods, the last one after a second's pause, crouched a little throughout."""
    for i in range(nods):
        if i == 3:
            wait(seconds=1.0)
        set_body_pose(height=-0.05, pitch=0.25, speed_scale=1.0)
        set_body_pose(height=-0.05, pitch=0.0, speed_scale=1.0)
    stand(speed_scale=0.6)
