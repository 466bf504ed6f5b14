def q_called_over_mid_delivery_ask_to_wait():
    """When called, beeps and pulses yellow for a few seconds, then walks over."""
    listen(timeout=5.0)
    play_sound(sound="beep")
    set_leds(color="yellow", pattern="pulse", duration=3.0)
    wait(seconds=3.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
