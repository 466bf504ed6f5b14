def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_bakery_regular_hurried_goodbye():
    """A happy sound, then 'see you tomorrow' while watching them go."""
    p = wait_until_walking()
    if p is None:
        return
    look_at_person(person=p)
    play_sound(sound="happy")
    say(text="See you tomorrow!")
    for i in range(20):
        q = nearest_person()
        if q is not None:
            look_at_person(person=q)
        wait(seconds=0.1)
