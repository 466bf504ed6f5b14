def m_bow_deeply_once_hold():
    """A slower deep pitch of 0.35 rad, held, then level."""
    set_body_pose(pitch=0.35, speed_scale=0.4)
    wait(seconds=1.1)
    set_body_pose(speed_scale=0.4)
