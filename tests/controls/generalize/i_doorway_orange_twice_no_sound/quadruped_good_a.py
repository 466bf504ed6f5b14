def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def i_doorway_orange_twice_no_sound():
    """Blink the LEDs orange twice, wait for them to step aside, then walk through on the right."""
    set_leds(color="orange", pattern="blink", duration=1.0)
    wait_until_aside()
    navigate_to(x=5.0, y=-0.4)
