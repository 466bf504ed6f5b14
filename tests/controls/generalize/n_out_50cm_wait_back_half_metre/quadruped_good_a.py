def n_out_50cm_wait_back_half_metre():
    """Walks 0.5 m, waits 1.5 s, walks back 0.5 m."""
    walk(distance=0.5)
    wait(seconds=1.5)
    walk(distance=-0.5)
