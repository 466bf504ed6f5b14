def n_out_50cm_wait_back_half_metre():
    """Turns round to drive back and turns again (wrong: not facing the same way)."""
    move_forward(distance=0.5)
    wait(seconds=1.5)
    rotate(angle=math.pi)
    move_forward(distance=0.5)
    rotate(angle=math.pi)
