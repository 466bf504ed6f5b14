def o_up_down_left_hold_each_2s():
    """Only glances each way for half a second (wrong: each pose is held for 2 s)."""
    tilt_head(angle=-0.4)
    wait(seconds=0.5)
    tilt_head(angle=0.4)
    wait(seconds=0.5)
    tilt_head(angle=0.0)
    pan_head(angle=0.6)
    wait(seconds=0.5)
    look_forward()
