def l_half_metre_thrice_chime_each_stop(step: float = 0.5, legs: int = 3):
    """Drives to points 0.5, 1.0 and 1.5 m ahead, slowly, chiming once it has stopped at each."""
    for i in range(legs):
        navigate_to(x=step * (i + 1), y=0.0, speed=0.3)
        wait(seconds=0.2)
        play_sound(sound="chime")
        wait(seconds=1.0)
