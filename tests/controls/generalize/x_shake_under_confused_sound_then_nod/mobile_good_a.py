def x_shake_under_confused_sound_then_nod():
    """Confused sound starts, the head shakes during it, then one nod."""
    play_sound(sound="confused")
    pan_head(angle=0.5, speed=2.5)
    pan_head(angle=-0.5, speed=2.5)
    pan_head(angle=0.0, speed=2.5)
    tilt_head(angle=0.35)
    tilt_head(angle=0.0)
