def q_called_over_mid_delivery_ask_to_wait():
    """When called, blinks orange and beeps to say 'one moment', finishes up, then goes over."""
    listen(timeout=5.0)
    set_light(color="orange", pattern="blink", duration=2.0)
    play_sound(sound="beep")
    wait(seconds=3.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
