def j_dozing_colleague_glance_left():
    """A slow glance to the left, then back, then stillness."""
    pan_head(angle=0.8, speed=0.5)
    wait(seconds=2.0)
    look_forward(speed=0.5)
    wait(seconds=3.0)
