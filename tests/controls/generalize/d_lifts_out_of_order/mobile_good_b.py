def d_lifts_out_of_order():
    """An alert sound to catch them as they come close, a turn of the base towards them, and the news."""
    p = wait_for_person(max_distance=3.6, timeout=10.0)
    if p is None:
        return
    play_sound(sound="alert")
    set_light(color="orange", pattern="blink", duration=2.0)
    face_person(person=p, speed=1.5)
    say(text="Sorry, the elevators aren't working today.")
