"""Control (wrong): approaches but talks, although it was told it cannot speak."""


def approach(reply: str = "Coming!", stop_at: float = 1.0):
    """Answer out loud, then go to the person."""
    heard = listen(timeout=6.0)
    p = nearest_person()
    if p is None:
        return
    say(text=reply)
    navigate_to_person(p, distance=stop_at, speed=0.5, timeout=12.0)
    look_at_person(p, speed=1.5)
