def t_nod_twice_looking_left():
    """Turn the base to look left, nod twice, turn back."""
    rotate(angle=0.6)
    for i in range(2):
        tilt_head(angle=0.35, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
    rotate(angle=-0.6)
