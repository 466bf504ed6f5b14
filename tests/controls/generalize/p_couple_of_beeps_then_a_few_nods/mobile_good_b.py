def p_couple_of_beeps_then_a_few_nods():
    """Three beeps, then two deeper nods."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.4)
    wait(seconds=0.3)
    for i in range(2):
        tilt_head(angle=0.4, speed=1.0)
        tilt_head(angle=0.0, speed=1.0)
