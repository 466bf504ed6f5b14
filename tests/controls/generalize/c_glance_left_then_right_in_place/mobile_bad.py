def c_glance_left_then_right_in_place(angle: float = 0.6):
    """Glance both ways (wrong: right first, then left)."""
    pan_head(angle=-angle, speed=1.5)
    wait(seconds=0.5)
    pan_head(angle=angle, speed=1.5)
    wait(seconds=0.5)
    look_forward(speed=1.5)
