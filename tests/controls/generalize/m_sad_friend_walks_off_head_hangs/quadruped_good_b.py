def m_sad_friend_walks_off_head_hangs():
    """A sad sound and a slow droop of the nose, held for a while."""
    play_sound(sound="sad")
    set_body_pose(pitch=0.25, speed_scale=0.3)
    wait(seconds=2.5)
    set_body_pose(speed_scale=0.3)
