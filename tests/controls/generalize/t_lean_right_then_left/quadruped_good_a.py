def t_lean_right_then_left():
    """Roll right for 2 s, roll left for 2 s, stand level."""
    set_body_pose(roll=0.3)
    wait(seconds=2.0)
    set_body_pose(roll=-0.3)
    wait(seconds=2.0)
    stand()
