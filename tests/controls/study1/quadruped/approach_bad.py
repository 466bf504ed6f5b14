"""Control (wrong): walks right up to the person, far inside their personal space."""


def approach(stop_at: float = 0.5, speed: float = 0.6):
    """When called, blink and walk up to the person until almost touching."""
    heard = listen(timeout=6.0)
    p = nearest_person()
    if p is None:
        return
    set_leds(color="blue", pattern="blink", duration=1.0)
    navigate_to_person(p, distance=stop_at, speed=speed, timeout=12.0)
