def m_scared_of_vacuum_back_away():
    """Crouches, then sidles back and a little to the right without turning, keeping the body low."""
    set_body_pose(height=-0.1)
    translate(forward=-0.45, left=-0.15, speed=0.3)
    wait(seconds=1.5)
