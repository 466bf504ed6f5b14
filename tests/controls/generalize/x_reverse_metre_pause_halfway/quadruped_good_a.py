def x_reverse_metre_pause_halfway():
    """Walk back 0.5 m, wait 2 s, walk back 0.5 m."""
    walk(distance=-0.5)
    wait(seconds=2.0)
    walk(distance=-0.5)
