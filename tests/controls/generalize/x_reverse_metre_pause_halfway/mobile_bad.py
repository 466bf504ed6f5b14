def x_reverse_metre_pause_halfway():
    """No stop halfway: one metre, then the pause."""
    move_forward(distance=-1.0)
    wait(seconds=2.0)
