def g_wave_yellow_dont_chase():
    """Wait for the wave, a steady yellow glow, a left paw wave, a happy sound, then keep facing her."""
    for i in range(80):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    set_leds(color="yellow", duration=2.5)
    wave_front_leg(leg="left", times=3)
    play_sound(sound="happy")
    for i in range(20):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=1.0)
        wait(seconds=0.1)
