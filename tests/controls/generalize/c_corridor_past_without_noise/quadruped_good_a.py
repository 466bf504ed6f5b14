def wait_for_aside(timeout: float = 35.0):
    """Wait until the person has stepped to the side and stopped; True if they did."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return True
        wait(seconds=0.2)
    return False


def c_corridor_past_without_noise():
    """Walk up a little, blink the LEDs green to ask, wait for room and walk past."""
    walk(distance=1.0, speed=0.3)
    set_leds(color="green", pattern="blink", brightness=0.5, duration=2.0)
    if wait_for_aside(timeout=35.0):
        navigate_to(x=5.0, y=-0.35, speed=0.4)
