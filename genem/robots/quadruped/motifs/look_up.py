def look_up(degrees: float = 15.0, seconds: float = 1.5):
    """Look up: raise the nose to look above, e.g. at something high or in hope.

    degrees: 5..22 deg
    seconds: 0.0..10.0 s
    """
    set_body_pose(pitch=-math.radians(degrees), speed_scale=0.6)
    wait(seconds=seconds)
    set_body_pose(pitch=0.0, speed_scale=0.6)
