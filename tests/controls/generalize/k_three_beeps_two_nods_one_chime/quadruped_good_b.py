def k_three_beeps_two_nods_one_chime():
    """Quick beeps, two deep slow nods, then the chime."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.4)
    for i in range(2):
        set_body_pose(pitch=0.35, speed_scale=0.4)
        set_body_pose(pitch=0.0, speed_scale=0.4)
    play_sound(sound="chime")
    wait(seconds=1.0)
