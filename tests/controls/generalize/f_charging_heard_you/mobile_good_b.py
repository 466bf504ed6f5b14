def f_charging_heard_you():
    """Turn on the spot towards them, a chime and a nod."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    play_sound(sound="chime")
    tilt_head(angle=0.3, speed=1.5)
    tilt_head(angle=0.0, speed=1.5)
