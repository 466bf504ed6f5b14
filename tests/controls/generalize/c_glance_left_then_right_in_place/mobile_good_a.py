def c_glance_left_then_right_in_place(angle: float = 0.6):
    """Pan the head left, then right, then back to the front; the base stays still."""
    pan_head(angle=angle, speed=1.5)
    wait(seconds=0.5)
    pan_head(angle=-angle, speed=1.5)
    wait(seconds=0.5)
    look_forward(speed=1.5)
