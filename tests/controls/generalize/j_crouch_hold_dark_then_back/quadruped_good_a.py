def j_crouch_hold_dark_then_back():
    """Crouch 20 cm down, hold 2 s, stand, walk back 0.6 m."""
    set_body_pose(height=-0.2)
    wait(seconds=2.0)
    stand()
    walk(distance=-0.6, speed=0.3)
