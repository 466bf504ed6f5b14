def w_playground_tag_chase_a_bit():
    """Follows the kid for a few seconds, then stops."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, speed=0.9, timeout=3.0)
