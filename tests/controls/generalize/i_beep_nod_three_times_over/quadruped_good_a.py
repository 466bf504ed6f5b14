def i_beep_nod_three_times_over():
    """Beep, body nod; three times."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.3)
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
