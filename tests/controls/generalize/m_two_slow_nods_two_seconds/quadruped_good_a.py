def m_two_slow_nods_two_seconds():
    """Two slow body nods: a second nose down, a second back up."""
    for i in range(2):
        set_body_pose(pitch=0.3, speed_scale=0.3)
        set_body_pose(pitch=0.0, speed_scale=0.3)
