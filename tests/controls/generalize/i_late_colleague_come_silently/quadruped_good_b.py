def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def i_late_colleague_come_silently():
    """A dim blue glow so they see it is coming, then a slow walk to 1.3 m."""
    p = wait_for_call()
    if p is None:
        return
    set_leds(color="blue", brightness=0.3)
    navigate_to_person(person=p, distance=1.3, speed=0.3, timeout=20.0)
    leds_off()
