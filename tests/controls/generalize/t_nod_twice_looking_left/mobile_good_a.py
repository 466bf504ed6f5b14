def t_nod_twice_looking_left():
    """Head turned left, two nods there, then straight ahead."""
    pan_head(angle=0.8)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    look_forward()
