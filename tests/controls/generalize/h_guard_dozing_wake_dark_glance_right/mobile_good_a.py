def h_guard_dozing_wake_dark_glance_right():
    """Lift the head slowly, glance right with the head and back, in silence and in the dark."""
    tilt_head(angle=0.0, speed=0.3)
    pan_head(angle=-0.7, speed=1.0)
    wait(seconds=1.0)
    pan_head(angle=0.0, speed=1.0)
