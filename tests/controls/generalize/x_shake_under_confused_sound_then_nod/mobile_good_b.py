def x_shake_under_confused_sound_then_nod():
    """Two swings each way at a moderate pace, the sound from the first swing."""
    pan_head(angle=0.4, speed=2.0)
    play_sound(sound="confused")
    pan_head(angle=-0.4, speed=2.0)
    pan_head(angle=0.4, speed=2.0)
    pan_head(angle=0.0, speed=2.0)
    wait(seconds=0.3)
    tilt_head(angle=0.3)
    look_forward()
