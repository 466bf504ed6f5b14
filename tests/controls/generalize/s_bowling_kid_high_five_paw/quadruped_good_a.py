def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_bowling_kid_high_five_paw():
    """Walks over, stops a metre away and holds up its right paw for a second and a half."""
    p = wait_until_speaking()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    raise_front_leg(leg="right", height=0.25)
    wait(seconds=1.5)
    lower_front_leg(leg="right")
