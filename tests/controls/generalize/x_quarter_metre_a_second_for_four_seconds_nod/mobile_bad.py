def x_quarter_metre_a_second_for_four_seconds_nod():
    """Drives at the default 0.5 m/s for 4 s (2 m)."""
    move_forward(distance=2.0, speed=0.5)
    tilt_head(angle=0.35)
    tilt_head(angle=0.0)
