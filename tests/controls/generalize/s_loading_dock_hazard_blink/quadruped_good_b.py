def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_loading_dock_hazard_blink():
    """Yellow blink, turns to them and walks up, stopping about 1.5 m away."""
    p = wait_until_speaking()
    if p is None:
        return
    set_leds(color="yellow", pattern="blink")
    face_person(person=p)
    walk(distance=1.6, speed=0.5)
    wait(seconds=0.5)
    leds_off()
