def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def m_sad_friend_walks_off_head_hangs():
    """Once they set off: body low and nose down for two seconds, then standing again."""
    wait_until_walking()
    set_body_pose(height=-0.1, pitch=0.3)
    wait(seconds=2.0)
    stand()
