def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def f_corridor_wide_berth():
    """A beep, then step sideways to the right-hand wall and walk straight past."""
    play_sound(sound="beep")
    wait_until_aside()
    translate(left=-0.5, speed=0.4)
    walk(distance=3.0, speed=0.5)
    walk(distance=3.0, speed=0.5)
