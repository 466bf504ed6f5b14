def t_lean_right_then_left():
    """Faster, shallower leans with the body a little lowered, then the neutral pose."""
    set_body_pose(height=-0.05, roll=0.25, speed_scale=0.9)
    wait(seconds=1.8)
    set_body_pose(height=-0.05, roll=-0.25, speed_scale=0.9)
    wait(seconds=1.8)
    set_body_pose(speed_scale=0.9)
