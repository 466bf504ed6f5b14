def x_quarter_metre_a_second_for_four_seconds_nod():
    """Two 0.5 m legs at 0.25 m/s, then a nod with look_forward."""
    move_forward(distance=0.5, speed=0.25)
    move_forward(distance=0.5, speed=0.25)
    wait(seconds=0.3)
    tilt_head(angle=0.4, speed=1.2)
    look_forward(speed=1.2)
