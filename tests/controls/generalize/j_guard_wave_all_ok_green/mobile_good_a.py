def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def j_guard_wave_all_ok_green():
    """Once they wave: eye contact, two green blinks and a nod."""
    p = wait_for_wave()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    set_light(color="green", pattern="blink", duration=1.0)
    tilt_head(angle=0.1, speed=1.5)
    look_at_person(person=p, speed=1.5)
    wait(seconds=0.5)
