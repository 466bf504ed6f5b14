def p_couple_of_beeps_then_a_few_nods():
    """Three beeps, then four quick body nods."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.4)
    wait(seconds=0.2)
    for i in range(4):
        set_body_pose(pitch=0.2, speed_scale=0.9)
        set_body_pose(pitch=0.0, speed_scale=0.9)
