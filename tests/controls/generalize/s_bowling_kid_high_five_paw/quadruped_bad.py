def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_bowling_kid_high_five_paw():
    """Raises its paw before setting off and puts it down, then walks over (wrong: the high five is on the way, too far away)."""
    p = wait_until_speaking()
    if p is None:
        return
    raise_front_leg(leg="right", height=0.25)
    wait(seconds=1.0)
    lower_front_leg(leg="right")
    navigate_to_person(person=p, distance=1.0)
