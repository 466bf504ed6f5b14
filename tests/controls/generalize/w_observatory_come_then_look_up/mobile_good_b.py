def w_observatory_come_then_look_up():
    """Turns to the astronomer, rolls to about two metres from them, and slowly looks up."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    move_forward(distance=p.distance - 1.8, speed=0.4)
    tilt_head(angle=-0.45, speed=0.5)
    wait(seconds=3.0)
    look_forward()
