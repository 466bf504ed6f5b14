def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def f_corridor_wide_berth():
    """Waits for them to step aside, then drives straight down the middle (wrong: it passes 0.75 m from them)."""
    set_light(color="yellow", pattern="blink", duration=2.0)
    wait_until_aside()
    navigate_to(x=6.0, y=0.0, speed=0.4)
