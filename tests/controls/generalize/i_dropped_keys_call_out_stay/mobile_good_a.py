def i_dropped_keys_call_out_stay():
    """Once she is near: look at her and call out about the keys."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    say(text="Excuse me! You've dropped your keys!")
