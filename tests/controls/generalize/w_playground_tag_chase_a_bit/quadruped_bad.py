def w_playground_tag_chase_a_bit():
    """Keeps chasing the kid all the way (wrong: far more than a couple of metres)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.9, timeout=12.0)
