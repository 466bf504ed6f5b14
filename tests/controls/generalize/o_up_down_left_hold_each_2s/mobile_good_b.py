def o_up_down_left_hold_each_2s(hold: float = 1.8):
    """Gentler, smaller looks held a little under 2 s each, back to centre between them."""
    tilt_head(angle=-0.3, speed=1.0)
    wait(seconds=hold)
    tilt_head(angle=0.0, speed=1.0)
    tilt_head(angle=0.35, speed=1.0)
    wait(seconds=hold)
    tilt_head(angle=0.0, speed=1.0)
    pan_head(angle=0.8, speed=1.0)
    wait(seconds=hold)
    look_forward(speed=1.0)
