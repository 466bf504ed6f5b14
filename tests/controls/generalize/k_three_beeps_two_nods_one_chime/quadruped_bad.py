def k_three_beeps_two_nods_one_chime():
    """Chimes before the nods (wrong order)."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
    for i in range(2):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
