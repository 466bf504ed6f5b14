def m_two_slow_nods_two_seconds():
    """Two slow nods with a short hold at the bottom, then standing level."""
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=0.35)
        wait(seconds=0.5)
        stand(speed_scale=0.35)
        wait(seconds=0.3)
