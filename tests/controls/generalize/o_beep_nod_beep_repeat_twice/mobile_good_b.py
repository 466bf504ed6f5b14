def o_beep_nod_beep_repeat_twice(times: int = 3):
    """Reads 'repeat twice' as once plus two repeats: beep, quick nod, beep, three times over."""
    for i in range(times):
        play_sound(sound="beep")
        wait(seconds=0.3)
        tilt_head(angle=0.35, speed=2.5)
        tilt_head(angle=0.0, speed=2.5)
        wait(seconds=0.2)
        play_sound(sound="beep")
        wait(seconds=0.6)
