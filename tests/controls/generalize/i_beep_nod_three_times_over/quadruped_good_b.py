def i_beep_nod_three_times_over():
    """Quick nods, each a moment after its beep."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
        set_body_pose(pitch=0.25, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
