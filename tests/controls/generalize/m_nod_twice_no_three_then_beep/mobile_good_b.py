def m_nod_twice_no_three_then_beep():
    """Three slower nods written out, a pause, then the beep."""
    tilt_head(angle=0.4, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    tilt_head(angle=0.35, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    tilt_head(angle=0.4, speed=1.0)
    look_forward(speed=1.0)
    wait(seconds=0.4)
    play_sound(sound="beep")
    wait(seconds=0.6)
