def k_sad_three_seconds_no_sound():
    """Hangs its head with the sad sound (wrong: without making any sound)."""
    play_sound(sound="sad")
    tilt_head(angle=0.5, speed=0.6)
    wait(seconds=3.0)
    tilt_head(angle=0.0, speed=0.8)
