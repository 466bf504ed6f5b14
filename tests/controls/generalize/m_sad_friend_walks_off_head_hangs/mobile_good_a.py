def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def m_sad_friend_walks_off_head_hangs():
    """Once they set off: the head sinks slowly, stays down two seconds, and comes back up."""
    wait_until_walking()
    tilt_head(angle=0.5, speed=0.5)
    wait(seconds=2.0)
    look_forward(speed=0.5)
