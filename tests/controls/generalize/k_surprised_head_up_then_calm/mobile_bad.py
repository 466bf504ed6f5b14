def k_surprised_head_up_then_calm():
    """Jerks the head up but never calms down (wrong: end looking straight ahead)."""
    tilt_head(angle=-0.4, speed=3.0)
    wait(seconds=1.5)
