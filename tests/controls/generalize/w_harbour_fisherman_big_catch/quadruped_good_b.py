def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_harbour_fisherman_big_catch():
    """Faces him and glows a pink pulse."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="pink", pattern="pulse", duration=3.0)
    wait(seconds=2.0)
