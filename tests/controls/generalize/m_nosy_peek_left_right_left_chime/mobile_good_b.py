def m_nosy_peek_left_right_left_chime():
    """Quick wide peeks written out, the head tipping a little too, then the chime with the head left as it is."""
    pan_head(angle=1.0, speed=2.0)
    pan_head(angle=-0.8, speed=2.0)
    tilt_head(angle=0.1, speed=2.0)
    pan_head(angle=0.9, speed=2.0)
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=0.8)
