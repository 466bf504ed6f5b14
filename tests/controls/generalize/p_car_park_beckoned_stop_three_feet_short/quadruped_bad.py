def p_car_park_beckoned_stop_three_feet_short():
    """Walks straight ahead without turning to them."""
    p = wait_for_person(max_distance=10.0)
    if p is None:
        return
    walk(distance=p.distance - 0.9)
