def x_reverse_metre_pause_halfway():
    """Translate back in two halves with the stop between."""
    translate(forward=-0.5, speed=0.3)
    wait(seconds=2.0)
    translate(forward=-0.5, speed=0.3)
