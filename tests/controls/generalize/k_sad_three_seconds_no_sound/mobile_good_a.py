def k_sad_three_seconds_no_sound():
    """Hangs its head for three seconds, silently, then looks up again."""
    tilt_head(angle=0.5, speed=0.6)
    wait(seconds=3.0)
    tilt_head(angle=0.0, speed=0.8)
