def w_bike_shop_flat_tyre_warning():
    """Plays the alert sound and blinks orange as the cyclist comes close."""
    p = wait_for_person(max_distance=3.4, timeout=10.0)
    if p is None:
        return
    play_sound(sound="alert")
    set_leds(color="orange", pattern="blink", duration=2.0)
    face_person(person=p)
