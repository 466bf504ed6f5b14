def p_couple_of_beeps_then_a_few_nods():
    """Two beeps, then three nods."""
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.5)
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
