def w_playground_tag_chase_a_bit():
    """Chases the kid for a few seconds, then stops and gives up with a happy sound."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="happy")
    navigate_to_person(person=p, distance=1.2, speed=0.8, timeout=3.0)
