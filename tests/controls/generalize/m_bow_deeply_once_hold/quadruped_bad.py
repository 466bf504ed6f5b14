def m_bow_deeply_once_hold():
    """A shallow 0.2 rad dip (wrong: not deep)."""
    set_body_pose(pitch=0.2)
    wait(seconds=1.0)
    stand()
