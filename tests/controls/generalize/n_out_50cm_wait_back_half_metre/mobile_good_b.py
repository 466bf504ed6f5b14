def n_out_50cm_wait_back_half_metre():
    """Slower out and back, a slightly longer wait, reversing the half metre at a different speed."""
    move_forward(distance=0.5, speed=0.3)
    wait(seconds=1.6)
    move_forward(distance=-0.5, speed=0.4)
    wait(seconds=0.3)
