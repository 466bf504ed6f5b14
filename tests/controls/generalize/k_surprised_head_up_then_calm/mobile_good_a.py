def k_surprised_head_up_then_calm():
    """The head snaps up, holds, then comes slowly back to level."""
    tilt_head(angle=-0.4, speed=3.0)
    wait(seconds=0.8)
    tilt_head(angle=0.0, speed=0.5)
