def wait_until_walking(timeout: float = 15.0):
    """Return the person once they start walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_station_friend_leaves_keep_waving():
    """As they set off: bye, then nods now and then while watching them go."""
    p = wait_until_walking()
    if p is None:
        return
    say(text="Bye! Safe travels!")
    for i in range(3):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
        tilt_head(angle=0.25)
        tilt_head(angle=0.0)
        wait(seconds=1.5)
