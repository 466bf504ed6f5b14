def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_restaurant_diner_waves_couple_of_minutes():
    """Turns to them, nods and says just a moment, with a yellow glow."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    set_light(color="yellow", duration=2.0)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="Be with you in just a moment!")
