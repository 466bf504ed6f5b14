def w_observatory_come_then_look_up():
    """Faces the astronomer, walks to a couple of metres from them, and rises with its nose up."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    walk(distance=p.distance - 1.8, speed=0.4)
    set_body_pose(height=0.05, pitch=-0.38, speed_scale=0.3)
    wait(seconds=2.5)
