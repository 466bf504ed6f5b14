def j_dozing_colleague_glance_left():
    """Turns its head to the left and a little down, and keeps watch over them quietly."""
    pan_head(angle=1.2, speed=0.4)
    tilt_head(angle=0.2, speed=0.4)
    wait(seconds=4.0)
