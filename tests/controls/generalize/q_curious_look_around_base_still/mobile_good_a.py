def q_curious_look_around_base_still():
    """Pans the head far left, then far right, pausing at each, then looks ahead."""
    pan_head(angle=1.0, speed=1.0)
    wait(seconds=0.5)
    pan_head(angle=-1.0, speed=1.0)
    wait(seconds=0.5)
    look_forward()
