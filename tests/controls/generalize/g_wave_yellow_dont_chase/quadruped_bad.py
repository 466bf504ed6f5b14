def g_wave_yellow_dont_chase():
    """Glows yellow as soon as it starts, before she waves, then waves a paw at her wave (wrong: the light is
    no reply to her)."""
    set_leds(color="yellow", duration=2.0)
    for i in range(80):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    wave_front_leg(leg="right", times=2)
