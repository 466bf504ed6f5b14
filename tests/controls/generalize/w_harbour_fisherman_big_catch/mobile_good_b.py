def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_harbour_fisherman_big_catch():
    """A blinking yellow light and an eager nod when he waves, staying where it is."""
    p = wait_until_waving()
    if p is None:
        return
    set_light(color="yellow", pattern="blink", duration=2.0)
    tilt_head(angle=0.3, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
