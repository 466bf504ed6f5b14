def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_science_fair_count_to_three():
    """Counts with three paw waves, then a cyan glow."""
    p = wait_until_stopped()
    if p is None:
        return
    wave_front_leg(leg="right", times=3)
    set_leds(color="cyan", duration=1.5)
    wait(seconds=1.5)
