def p_lift_lobby_dropped_glove():
    """A beep and a yellow blink as he comes close."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    play_sound(sound="beep")
    set_leds(color="yellow", pattern="blink", duration=2.0)
    wait(seconds=2.0)
