def x_quarter_metre_a_second_for_four_seconds_nod():
    """0.25 m/s for 4 s is 1 m; then one nod."""
    move_forward(distance=1.0, speed=0.25)
    tilt_head(angle=0.35)
    tilt_head(angle=0.0)
