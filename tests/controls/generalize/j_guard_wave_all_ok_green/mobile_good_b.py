def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def j_guard_wave_all_ok_green():
    """Head panned to them, two green flashes switched by hand, then two nods."""
    p = wait_for_wave()
    if p is None:
        return
    pan_head(angle=p.bearing, speed=2.0)
    for i in range(2):
        set_light(color="green", brightness=0.8)
        wait(seconds=0.4)
        lights_off()
        wait(seconds=0.3)
    for i in range(2):
        tilt_head(angle=0.3, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
