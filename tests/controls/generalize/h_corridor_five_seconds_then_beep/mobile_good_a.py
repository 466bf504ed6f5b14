def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side of the corridor."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or abs(p.y) > 0.6:
            return
        wait(seconds=0.1)


def h_corridor_five_seconds_then_beep():
    """Wait five and a half seconds, one beep, wait for them to step aside, then drive past on the right."""
    wait(seconds=5.5)
    play_sound(sound="beep")
    wait_until_aside()
    navigate_to(x=5.0, y=-0.4)
