def y_clock_museum_wake_bow_sleep():
    """Lifts its head, bows, and lets its head hang again."""
    tilt_head(angle=0.0, speed=0.8)
    wait(seconds=0.5)
    tilt_head(angle=0.5)
    tilt_head(angle=0.0)
    wait(seconds=0.5)
    tilt_head(angle=0.7, speed=0.6)
    wait(seconds=1.0)
