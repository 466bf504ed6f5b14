def w_playground_tag_chase_a_bit():
    """Once the kid has run past, turns after them and trots two metres that way."""
    for i in range(80):
        p = nearest_person()
        if p is not None and p.bearing < 0:
            break
        wait(seconds=0.1)
    face_point(x=2.5, y=-4.0, speed=1.2)
    walk(distance=2.0, speed=0.9)
