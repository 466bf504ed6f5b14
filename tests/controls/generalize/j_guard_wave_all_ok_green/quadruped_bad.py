def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def j_guard_wave_all_ok_green():
    """Three green blinks (wrong count: two)."""
    p = wait_for_wave()
    if p is None:
        return
    set_leds(color="green", pattern="blink", duration=1.5)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
    wait(seconds=0.5)
