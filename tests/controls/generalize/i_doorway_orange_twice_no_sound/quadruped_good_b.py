def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def i_doorway_orange_twice_no_sound():
    """Two timed orange flashes, a second's extra wait once they are aside, then a sidestep and a walk through."""
    for i in range(2):
        set_leds(color="orange", duration=0.4)
        wait(seconds=0.8)
    wait_until_aside()
    wait(seconds=1.0)
    translate(left=-0.3)
    walk(distance=4.5, speed=0.4)
