def j_crouch_hold_dark_then_back():
    """Walks back first and crouches afterwards (wrong order: the walk comes last)."""
    walk(distance=-0.6, speed=0.3)
    set_body_pose(height=-0.2)
    wait(seconds=2.0)
    stand()
