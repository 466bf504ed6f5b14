def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def g_corridor_phone_call_turn_back():
    """Asks them to let it through and goes past (wrong: it was not to disturb them, but to go back)."""
    say(text="Excuse me, may I get past?")
    wait_until_aside()
    navigate_to(x=6.0, y=-0.3, speed=0.4)
