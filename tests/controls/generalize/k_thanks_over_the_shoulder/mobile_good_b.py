def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_thanks_over_the_shoulder():
    """A chime and 'no trouble at all, any time' while watching them go."""
    p = wait_until_walking()
    if p is None:
        return
    play_sound(sound="chime")
    wait(seconds=0.5)
    say(text="No trouble at all, any time!", wait=False)
    for i in range(15):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
