def g_called_over_blue_first():
    """Drives over first and lights up blue only on arrival (wrong: the light was to come before setting off)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, timeout=20.0)
    set_light(color="blue", pattern="blink", duration=1.5)
