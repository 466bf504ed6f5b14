def p_half_meter_then_twice_that():
    """Goes 0.5 m and 1 m but never stops in between."""
    walk(distance=0.5)
    walk(distance=1.0)
