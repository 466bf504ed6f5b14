def t_shake_no_then_nod_yes_twice():
    """Faster shake twice over, then two nods."""
    for i in range(2):
        set_body_pose(yaw=0.35, speed_scale=1.0)
        set_body_pose(yaw=-0.35, speed_scale=1.0)
    stand(speed_scale=1.0)
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=0.9)
        set_body_pose(pitch=0.0, speed_scale=0.9)
