def i_dropped_keys_call_out_stay():
    """Three quick beeps while she is close, with a bright LED flash to go with them."""
    p = wait_for_person(max_distance=3.3, timeout=10.0)
    if p is None:
        return
    set_leds(color="yellow", pattern="blink", duration=1.5)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
