def f_come_here_ready_to_help(stop_at: float = 1.2):
    """Turn to them, roll up, then a green light and a ready-to-help line."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.8)
    move_forward(distance=p.distance - stop_at, speed=0.4)
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="green", duration=2.0)
    say(text="Ready to help whenever you are!")
