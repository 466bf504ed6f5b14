def confused():
    """Confused: show puzzlement or not understanding (a confused sound and a cocked, wondering head)."""
    play_sound(sound="confused")
    pan_head(angle=0.3, speed=1.5)
    tilt_head(angle=-0.15, speed=1.5)
    pan_head(angle=-0.3, speed=1.0)
    wait(seconds=0.4)
    look_forward(speed=1.5)
