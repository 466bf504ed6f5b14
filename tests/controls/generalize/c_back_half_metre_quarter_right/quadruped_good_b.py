def c_back_half_metre_quarter_right():
    """Step back half a metre without turning, settle for a moment, then turn right slowly."""
    translate(forward=-0.5, left=0.0, speed=0.25)
    wait(seconds=0.5)
    rotate(angle=-1.5708, speed=0.5)
