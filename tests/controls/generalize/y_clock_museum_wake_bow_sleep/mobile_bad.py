def y_clock_museum_wake_bow_sleep():
    """Wakes up and bows, but stays awake (wrong: does not go back to sleep)."""
    tilt_head(angle=0.0, speed=0.8)
    wait(seconds=0.5)
    tilt_head(angle=0.5)
    tilt_head(angle=0.0)
    wait(seconds=1.0)
