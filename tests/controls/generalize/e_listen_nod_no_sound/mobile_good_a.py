def e_listen_nod_no_sound(lines: int = 3):
    """Look at them and nod after each thing they say, silently."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    for i in range(lines):
        listen(timeout=10.0)
        wait(seconds=1.0)
        tilt_head(angle=0.35, speed=1.2)
        tilt_head(angle=0.0, speed=1.2)
