def m_nod_twice_no_three_then_beep():
    """Three body nods, then a beep."""
    for i in range(3):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
