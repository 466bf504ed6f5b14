def g_called_over_blue_first():
    """Turn to them, a blue glow and a paw wave, then walk over slowly with the glow still on."""
    for i in range(50):
        p = nearest_person()
        if p is not None and p.last_said != "":
            break
        wait(seconds=0.1)
    face_person(person=p)
    set_leds(color="blue", brightness=0.7)
    wave_front_leg(leg="right", times=1)
    navigate_to_person(person=p, distance=1.2, speed=0.35, timeout=20.0)
    leds_off()
