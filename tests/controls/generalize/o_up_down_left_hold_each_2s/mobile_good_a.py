def o_up_down_left_hold_each_2s():
    """Head up, down, left, each held 2 s, then straight ahead."""
    tilt_head(angle=-0.4)
    wait(seconds=2.0)
    tilt_head(angle=0.4)
    wait(seconds=2.0)
    tilt_head(angle=0.0)
    pan_head(angle=0.6)
    wait(seconds=2.0)
    look_forward()
