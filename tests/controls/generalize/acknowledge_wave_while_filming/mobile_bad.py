def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def acknowledge_wave_while_filming(depth: float = 0.25):
    """When they wave: look at them and nod (the head moves)."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    tilt_head(angle=depth, speed=1.5)
    look_at_person(person=p, speed=1.5)
    set_light(color="green", pattern="solid", brightness=0.8, duration=2.0)
