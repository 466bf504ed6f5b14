def p_half_meter_then_twice_that():
    """Half a metre slowly, a short stop, then two more half metres."""
    move_forward(distance=0.5, speed=0.3)
    wait(seconds=0.5)
    move_forward(distance=0.5)
    move_forward(distance=0.5)
