def d_lifts_out_of_order(near: float = 3.4):
    """An alert sound and red blinking as they come close, turning to face them."""
    p = wait_for_person(max_distance=near, timeout=10.0)
    if p is None:
        return
    play_sound(sound="alert")
    set_leds(color="red", pattern="blink", duration=2.0)
    face_person(person=p, speed=1.2)
    wait(seconds=1.0)
