def f_come_here_ready_to_help(stop_at: float = 1.2):
    """Turn, walk up, face them again, then a green glow and a happy sound."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.8)
    walk(distance=p.distance - stop_at, speed=0.4)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.8)
    set_leds(color="green", duration=2.0)
    play_sound(sound="happy")
