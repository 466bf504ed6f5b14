def k_nod_3x():
    """Three slower, deeper nods written out, with a short pause before the last."""
    tilt_head(angle=0.4, speed=1.0)
    tilt_head(angle=-0.05, speed=1.0)
    tilt_head(angle=0.4, speed=1.0)
    tilt_head(angle=-0.05, speed=1.0)
    wait(seconds=0.3)
    tilt_head(angle=0.4, speed=1.0)
    look_forward(speed=1.0)
