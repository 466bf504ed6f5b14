def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_wedding_guest_asks_for_a_dance():
    """A slow full spin on the spot with purple lights."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="purple", pattern="wave")
    rotate(angle=6.28, speed=1.0)
    leds_off()
