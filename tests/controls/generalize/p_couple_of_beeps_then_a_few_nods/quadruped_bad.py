def p_couple_of_beeps_then_a_few_nods():
    """Nods first and beeps after: the wrong order."""
    for i in range(3):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.5)
