def p_car_park_beckoned_stop_three_feet_short():
    """Reads 3 feet as 3 metres and hardly moves."""
    p = wait_for_person(max_distance=10.0)
    if p is None:
        return
    navigate_to_person(person=p, distance=3.0)
