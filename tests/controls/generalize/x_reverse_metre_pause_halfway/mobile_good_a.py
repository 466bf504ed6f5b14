def x_reverse_metre_pause_halfway():
    """Back 0.5 m, wait 2 s, back 0.5 m."""
    move_forward(distance=-0.5)
    wait(seconds=2.0)
    move_forward(distance=-0.5)
