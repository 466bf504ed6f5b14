def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_trailhead_see_hiker_off():
    """Goes a metre and a half with them, then blinks green and nods goodbye."""
    p = wait_until_walking()
    if p is None:
        return
    move_forward(distance=1.5, speed=0.4)
    set_light(color="green", pattern="blink", duration=2.0)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
