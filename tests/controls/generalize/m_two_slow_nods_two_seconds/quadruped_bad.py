def m_two_slow_nods_two_seconds():
    """Two nods at the default speed (wrong: not slow)."""
    for i in range(2):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
