def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def f_corridor_wide_berth():
    """Ask in words, then keep to the right-hand wall all the way past."""
    say(text="Excuse me, could I get by, please?")
    wait_until_aside()
    navigate_to(x=1.5, y=-0.6, speed=0.35)
    navigate_to(x=4.5, y=-0.6, speed=0.35)
    navigate_to(x=6.0, y=-0.2, speed=0.4)
