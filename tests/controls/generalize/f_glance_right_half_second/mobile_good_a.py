def f_glance_right_half_second():
    """Head right, half a second, head back."""
    pan_head(angle=-0.6, speed=2.0)
    wait(seconds=0.5)
    look_forward(speed=2.0)
