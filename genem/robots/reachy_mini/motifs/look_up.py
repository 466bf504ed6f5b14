def look_up(degrees: float = 25.0, seconds: float = 1.5):
    """Look up: raise the head to look at something above, hold, then level again.

    degrees: 5..40 deg
    seconds: 0.0..10.0 s
    """
    set_head_pose(pitch=-math.radians(degrees), z=0.015, duration=0.5)
    wait(seconds=seconds)
    set_head_pose(pitch=0.0, z=0.0, duration=0.5)
