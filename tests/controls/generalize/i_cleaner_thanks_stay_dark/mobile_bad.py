def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_cleaner_thanks_stay_dark():
    """Thanks them back with a green glow (wrong: the lights were to stay off)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="green", duration=2.0)
    say(text="You're welcome!")
