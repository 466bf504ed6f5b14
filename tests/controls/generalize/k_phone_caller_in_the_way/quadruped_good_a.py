def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def k_phone_caller_in_the_way():
    """A blinking white LED signal, then past them on the right."""
    set_leds(color="white", pattern="blink", duration=1.5)
    wait_until_aside()
    navigate_to(x=5.0, y=-0.4)
