def d_alarm_wake_ready():
    """Look forward, glance left and right, then a happy sound and a nod."""
    look_forward(speed=0.8)
    pan_head(angle=0.5, speed=1.0)
    pan_head(angle=-0.5, speed=1.0)
    look_forward(speed=1.0)
    play_sound(sound="happy")
    tilt_head(angle=0.25, speed=1.5)
    tilt_head(angle=0.0, speed=1.5)
