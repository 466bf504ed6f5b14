def n_out_50cm_wait_back_half_metre():
    """Doesn't wait at the far end (wrong: a 1.5 s pause is asked for)."""
    walk(distance=0.5)
    walk(distance=-0.5)
