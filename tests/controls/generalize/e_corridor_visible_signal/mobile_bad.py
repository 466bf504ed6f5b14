def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def e_corridor_visible_signal():
    """Beep at them, then pass (wrong: they cannot hear a beep, and nothing is visible)."""
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait_until_aside()
    navigate_to(x=6.0, y=-0.3, speed=0.4)
