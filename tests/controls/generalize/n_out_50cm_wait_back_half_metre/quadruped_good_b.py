def n_out_50cm_wait_back_half_metre():
    """Steps forward and back with translate, waiting 1.5 s between."""
    translate(forward=0.5, speed=0.3)
    wait(seconds=1.5)
    translate(forward=-0.5, speed=0.3)
