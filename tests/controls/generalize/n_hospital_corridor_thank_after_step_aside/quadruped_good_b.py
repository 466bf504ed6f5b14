def wait_until_aside(timeout: float = 15.0):
    """Return the person once they are stepping aside or have stepped out of the middle, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.walking or abs(p.y) > 0.5):
            return p
        wait(seconds=0.1)
    return None


def n_hospital_corridor_thank_after_step_aside():
    """An orange blink to ask; once they have moved, a paw wave as thanks; then sidles past."""
    walk(distance=0.8, speed=0.4)
    set_leds(color="orange", pattern="blink", duration=1.5)
    p = wait_until_aside()
    wait(seconds=1.5)
    wave_front_leg(leg="left", times=1)
    translate(left=-0.3, speed=0.3)
    walk(distance=3.0)
