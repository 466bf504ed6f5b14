def g_wave_yellow_dont_chase():
    """Flashes yellow at her wave and then drives after her (wrong: it was not to go after her)."""
    for i in range(80):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    p = nearest_person()
    if p is None:
        return
    set_light(color="yellow", pattern="blink", duration=2.0)
    navigate_to_person(person=p, distance=1.2, speed=0.6, timeout=6.0)
