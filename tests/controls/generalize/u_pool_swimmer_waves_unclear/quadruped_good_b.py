def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_pool_swimmer_waves_unclear():
    """Faces the swimmer, tilts its body as if asking, and blinks its LEDs blue."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p, speed=1.2)
    set_leds(color="blue", pattern="blink", duration=2.0)
    set_body_pose(roll=0.2)
    set_body_pose(roll=0.0)
    wait(seconds=1.0)
