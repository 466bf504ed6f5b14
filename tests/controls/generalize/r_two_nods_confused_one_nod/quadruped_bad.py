def r_two_nods_confused_one_nod():
    """Two body nods, one more, and the confused sound last (wrong order)."""
    for i in range(3):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
    play_sound(sound="confused")
    wait(seconds=1.0)
