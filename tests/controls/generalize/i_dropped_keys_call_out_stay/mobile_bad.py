def i_dropped_keys_call_out_stay():
    """Only flashes a light at her and watches (wrong: she cannot hear that)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    set_light(color="orange", pattern="blink", duration=2.0)
    for i in range(30):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p)
        wait(seconds=0.1)
