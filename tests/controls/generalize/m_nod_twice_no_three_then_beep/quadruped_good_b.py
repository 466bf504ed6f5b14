def m_nod_twice_no_three_then_beep():
    """Three deeper, slower nods with the body dipping, standing, then a beep."""
    for i in range(3):
        set_body_pose(height=-0.05, pitch=0.3, speed_scale=0.5)
        set_body_pose(pitch=0.0, speed_scale=0.5)
    stand()
    play_sound(sound="beep")
    wait(seconds=0.8)
