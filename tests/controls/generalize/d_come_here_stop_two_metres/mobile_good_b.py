def d_come_here_stop_two_metres():
    """Listen for the call, face them, drive straight until two metres away, and look at them."""
    heard = listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    move_forward(distance=p.distance - 2.0, speed=0.3)
    p = nearest_person()
    look_at_person(person=p, speed=1.0)
