def waiter_with_full_tray(back: float = 0.5, hold: float = 6.0):
    """Back off a little from their path, then keep still with the head down until they are gone."""
    move_forward(distance=-back, speed=0.3)
    tilt_head(angle=0.3, speed=1.0)
    wait(seconds=hold)
    look_forward(speed=1.0)
