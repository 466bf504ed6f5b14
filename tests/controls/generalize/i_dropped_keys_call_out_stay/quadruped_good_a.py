def i_dropped_keys_call_out_stay():
    """Once she is near: the alert sound and a turn on the spot to face her."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="alert")
    face_person(person=p)
    wait(seconds=1.0)
