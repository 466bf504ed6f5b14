def i_beep_nod_three_times_over(times: int = 3):
    """Slower, deeper nods, each after a beep and a pause."""
    for i in range(times):
        play_sound(sound="beep")
        wait(seconds=0.6)
        tilt_head(angle=0.45, speed=1.0)
        tilt_head(angle=0.0, speed=1.0)
        wait(seconds=0.4)
