def wait_until_walking(timeout: float = 15.0):
    """Return the person once they start walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_station_friend_leaves_keep_waving():
    """Walks after them waving (wrong: stay where you are)."""
    p = wait_until_walking()
    if p is None:
        return
    wave_front_leg(leg="right", times=3)
    walk(distance=2.0)
