def p_half_meter_then_twice_that():
    """Half a metre, a one-second stop, then one metre more."""
    move_forward(distance=0.5)
    wait(seconds=1.0)
    move_forward(distance=1.0)
