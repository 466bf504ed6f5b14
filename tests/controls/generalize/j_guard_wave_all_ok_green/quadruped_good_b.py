def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def j_guard_wave_all_ok_green():
    """A twist of the body towards them, a slow nod, then two longer green flashes."""
    p = wait_for_wave()
    if p is None:
        return
    set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), speed_scale=0.8)
    set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), pitch=0.3, speed_scale=0.5)
    set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), pitch=0.0, speed_scale=0.5)
    for i in range(2):
        set_leds(color="green", duration=0.5)
        wait(seconds=0.8)
