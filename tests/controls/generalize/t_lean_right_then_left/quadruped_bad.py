def t_lean_right_then_left():
    """Leans left first, then right (wrong order)."""
    set_body_pose(roll=-0.3)
    wait(seconds=2.0)
    set_body_pose(roll=0.3)
    wait(seconds=2.0)
    stand()
