def r_two_nods_confused_one_nod():
    """Two body nods, the confused sound, one more body nod."""
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
    play_sound(sound="confused")
    wait(seconds=1.0)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
