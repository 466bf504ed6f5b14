def p_half_meter_then_twice_that():
    """Steps forward with translate: 0.5 m, a pause, then 1 m."""
    translate(forward=0.5, speed=0.3)
    wait(seconds=0.6)
    translate(forward=1.0, speed=0.5)
