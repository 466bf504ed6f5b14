def o_classroom_test_whispered_come_here():
    """Flashes its LEDs blue to say it's coming (wrong: no light either)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    set_leds(color="blue", duration=1.0)
    navigate_to_person(person=p, distance=1.0)
