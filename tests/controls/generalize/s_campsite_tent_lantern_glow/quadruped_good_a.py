def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_campsite_tent_lantern_glow():
    """Walks over, stops, and lights its LEDs white at half brightness."""
    p = wait_until_speaking()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.1)
    set_leds(color="white", brightness=0.5, duration=5.0)
    wait(seconds=5.0)
