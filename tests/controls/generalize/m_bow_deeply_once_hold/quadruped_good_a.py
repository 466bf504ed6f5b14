def m_bow_deeply_once_hold():
    """Body low and nose right down, held a second, then standing."""
    set_body_pose(height=-0.1, pitch=0.4)
    wait(seconds=1.0)
    stand()
