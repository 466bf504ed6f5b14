def p_couple_of_beeps_then_a_few_nods():
    """Only one beep before the nods."""
    play_sound(sound="beep")
    wait(seconds=0.5)
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
