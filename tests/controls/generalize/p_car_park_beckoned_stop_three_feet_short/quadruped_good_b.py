def p_car_park_beckoned_stop_three_feet_short():
    """Faces them and walks straight up, stopping about a metre short."""
    p = wait_for_person(max_distance=10.0)
    if p is None:
        return
    face_person(person=p)
    walk(distance=p.distance - 1.0, speed=0.4)
