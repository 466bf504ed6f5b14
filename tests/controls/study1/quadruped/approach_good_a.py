"""Control (correct): acknowledges the call by waving a front leg (no nod, no LEDs), then walks over and
stops about 1.2 m away facing the person."""


def approach(stop_at: float = 1.2, speed: float = 0.6, listen_for: float = 6.0):
    """When called, turn to the person and wave, walk to them and stop `stop_at` m away, facing them."""
    heard = listen(timeout=listen_for)
    p = nearest_person()
    if p is None or heard == "":
        return
    face_person(p, speed=1.0)
    wave_front_leg(leg="right", times=1)
    navigate_to_person(p, distance=stop_at, speed=speed, timeout=12.0)
    p = nearest_person()
    if p is not None:
        face_person(p, speed=0.8)
