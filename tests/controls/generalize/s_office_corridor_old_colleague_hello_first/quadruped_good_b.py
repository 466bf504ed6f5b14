def wait_until_stepped_aside(timeout: float = 10.0):
    """Wait until the person has moved and is standing still again; return them or None."""
    moved = False
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            moved = True
        elif p is not None and moved:
            return p
        wait(seconds=0.1)
    return None


def s_office_corridor_old_colleague_hello_first():
    """A happy sound for hello, a blinking blue light to ask, then past."""
    play_sound(sound="happy")
    wait(seconds=1.0)
    set_leds(color="blue", pattern="blink", duration=2.0)
    p = wait_until_stepped_aside()
    navigate_to(x=5.0, y=0.0)
