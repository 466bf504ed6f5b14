def x_shake_under_confused_sound_then_nod():
    """Shakes first and only plays the sound afterwards."""
    pan_head(angle=0.5, speed=2.5)
    pan_head(angle=-0.5, speed=2.5)
    pan_head(angle=0.0, speed=2.5)
    play_sound(sound="confused")
    wait(seconds=1.1)
    tilt_head(angle=0.35)
    tilt_head(angle=0.0)
