def c_wake_quietly_house_asleep():
    """Slowly lift the head to level, nothing else."""
    tilt_head(angle=0.0, speed=0.3)
