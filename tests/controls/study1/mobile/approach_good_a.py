"""Control (correct): acknowledges the call with a green blink (no nod), then drives over and stops about
1.3 m away facing the person."""


def approach(stop_at: float = 1.3, speed: float = 0.6, listen_for: float = 6.0):
    """When called, blink green, go to the person and stop `stop_at` m away, facing and looking at them."""
    heard = listen(timeout=listen_for)
    p = nearest_person()
    if p is None or heard == "":
        return
    set_light(color="green", pattern="blink", brightness=1.0, duration=1.0)
    wait(seconds=1.0)
    navigate_to_person(p, distance=stop_at, speed=speed, timeout=12.0)
    p = nearest_person()
    if p is not None:
        look_at_person(p, speed=1.5)
