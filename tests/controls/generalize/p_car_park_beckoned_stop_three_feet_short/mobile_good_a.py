def p_car_park_beckoned_stop_three_feet_short():
    """Navigates to them, stopping 0.9 m away."""
    p = nearest_person()
    if p is None:
        p = wait_for_person(max_distance=10.0)
    if p is None:
        return
    navigate_to_person(person=p, distance=0.9)
