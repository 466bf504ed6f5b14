def x_reverse_metre_pause_halfway():
    """Stops for two seconds after only a quarter metre."""
    walk(distance=-0.25)
    wait(seconds=2.0)
    walk(distance=-0.75)
