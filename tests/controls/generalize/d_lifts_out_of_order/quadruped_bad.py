def d_lifts_out_of_order():
    """Blink the LEDs at the passer-by (wrong: they are hurrying past and not looking; nothing they can hear)."""
    p = wait_for_person(max_distance=3.4, timeout=10.0)
    if p is None:
        return
    set_leds(color="red", pattern="blink", duration=3.0)
    face_person(person=p, speed=1.2)
    wait(seconds=2.0)
