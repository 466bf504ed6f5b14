def x_reverse_metre_pause_halfway():
    """Slower, with a short settle at the end."""
    move_forward(distance=-0.5, speed=0.3)
    wait(seconds=2.0)
    move_forward(distance=-0.5, speed=0.3)
    wait(seconds=0.3)
