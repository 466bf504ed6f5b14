def i_beep_nod_three_times_over():
    """Nods before each beep (wrong: the beep comes first)."""
    for i in range(3):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
        play_sound(sound="beep")
        wait(seconds=0.3)
