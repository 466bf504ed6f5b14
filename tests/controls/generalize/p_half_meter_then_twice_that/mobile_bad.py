def p_half_meter_then_twice_that():
    """Goes the same half metre again instead of twice that distance."""
    move_forward(distance=0.5)
    wait(seconds=1.0)
    move_forward(distance=0.5)
