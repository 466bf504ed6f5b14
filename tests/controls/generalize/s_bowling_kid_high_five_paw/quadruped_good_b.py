def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_bowling_kid_high_five_paw():
    """Happy sound, walks up close, raises its left paw high and holds it."""
    p = wait_until_speaking()
    if p is None:
        return
    play_sound(sound="happy")
    navigate_to_person(person=p, distance=0.9)
    raise_front_leg(leg="left", height=0.3)
    wait(seconds=2.0)
    lower_front_leg(leg="left")
