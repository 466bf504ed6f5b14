def p_couple_of_beeps_then_a_few_nods():
    """Two beeps, then three body nods."""
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.5)
    for i in range(3):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
