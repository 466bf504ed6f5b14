def g_called_over_blue_first():
    """When called: a blue flash, then walk over and stop a metre away, facing them."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    set_leds(color="blue", pattern="blink", duration=1.5)
    wait(seconds=1.5)
    navigate_to_person(person=p, distance=1.0, timeout=20.0)
