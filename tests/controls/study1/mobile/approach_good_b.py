"""Control (correct): two nods at the person, then it turns and drives straight at them, stopping 0.9 m short."""


def approach(stop_at: float = 0.9, speed: float = 0.4, nods: int = 2, dip: float = 0.15):
    """Look at the caller and nod `nods` times (down to `dip`), face them, drive to `stop_at` m from them and
    look up at them."""
    heard = listen(timeout=6.0)
    p = nearest_person()
    if p is None or heard == "":
        return
    look_at_person(p, speed=2.0)
    for i in range(nods):
        tilt_head(angle=dip, speed=2.0)
        look_at_person(p, speed=2.0)
    face_person(p, speed=1.0)
    look_at_person(p, speed=2.0)
    move_forward(distance=p.distance - stop_at, speed=speed)
    look_at_person(p, speed=1.5)
