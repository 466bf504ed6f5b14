def i_dropped_keys_call_out_stay():
    """Two alert sounds as she comes close, then the head follows her from where it stands."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    play_sound(sound="alert")
    wait(seconds=0.8)
    play_sound(sound="alert")
    for i in range(30):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p)
        wait(seconds=0.1)
