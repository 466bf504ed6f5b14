def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def p_lift_lobby_shushed_by_caller():
    """Apologises out loud."""
    p = wait_until_speaking()
    if p is None:
        return
    say(text="Oh, sorry!")
    wait(seconds=6.0)
