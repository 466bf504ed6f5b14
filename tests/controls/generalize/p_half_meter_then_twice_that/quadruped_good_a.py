def p_half_meter_then_twice_that():
    """Walks half a metre, stops for a second, then walks a metre."""
    walk(distance=0.5)
    wait(seconds=1.0)
    walk(distance=1.0)
