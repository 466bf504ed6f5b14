def r_look_down_left_two_seconds():
    """Tilts down first, then pans left, holds, and comes back one axis at a time."""
    tilt_head(angle=0.4, speed=2.0)
    pan_head(angle=0.8, speed=2.0)
    wait(seconds=1.8)
    pan_head(angle=0.0, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
