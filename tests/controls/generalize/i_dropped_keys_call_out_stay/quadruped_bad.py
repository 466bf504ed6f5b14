def i_dropped_keys_call_out_stay():
    """Walks after her beeping (wrong: it was not to leave its spot)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="beep")
    navigate_to_person(person=p, distance=1.0, timeout=5.0)
