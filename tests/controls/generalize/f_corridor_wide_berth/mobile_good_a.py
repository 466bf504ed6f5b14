def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def f_corridor_wide_berth():
    """Blink a light at them, wait for them to step aside, and pass along the far side."""
    set_light(color="yellow", pattern="blink", duration=2.0)
    wait_until_aside()
    navigate_to(x=3.0, y=-0.55, speed=0.4)
    navigate_to(x=6.0, y=-0.3, speed=0.4)
