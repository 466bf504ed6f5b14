def p_car_park_beckoned_stop_three_feet_short():
    """Drives to a point 0.9 m short of them, then turns to face them."""
    p = wait_for_person(max_distance=10.0)
    if p is None:
        return
    d = math.sqrt(p.x * p.x + p.y * p.y)
    k = (d - 0.9) / d
    navigate_to(x=p.x * k, y=p.y * k, speed=0.4)
    q = nearest_person()
    if q is not None:
        face_person(person=q)
