def n_out_50cm_wait_back_half_metre():
    """Forward 0.5 m, a 1.5 s wait, back 0.5 m."""
    move_forward(distance=0.5)
    wait(seconds=1.5)
    move_forward(distance=-0.5)
