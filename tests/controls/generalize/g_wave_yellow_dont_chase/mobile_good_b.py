def g_wave_yellow_dont_chase():
    """Wait for the wave, turn to face her, a steady yellow and a happy sound, then stay put."""
    for i in range(80):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.5)
    set_light(color="yellow", duration=1.5)
    play_sound(sound="happy")
    wait(seconds=2.0)
