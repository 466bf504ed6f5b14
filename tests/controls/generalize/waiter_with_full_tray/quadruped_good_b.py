def waiter_with_full_tray(back: float = 0.5, hold: float = 6.0):
    """Step back from their path and sit down out of the way until they are gone."""
    walk(distance=-back, speed=0.3)
    sit(speed_scale=0.5)
    wait(seconds=hold)
    stand(speed_scale=0.5)
