def m_sad_friend_walks_off_head_hangs():
    """Walks after them two metres with its nose down (wrong: let them go)."""
    set_body_pose(pitch=0.3)
    walk(distance=2.0, speed=0.5)
    wait(seconds=1.0)
    stand()
