def look_down(degrees: float = 15.0, seconds: float = 1.5):
    """Look down: lower the nose to look at the floor, e.g. to inspect something or seem shy.

    degrees: 5..22 deg
    seconds: 0.0..10.0 s
    """
    set_body_pose(pitch=math.radians(degrees), speed_scale=0.6)
    wait(seconds=seconds)
    set_body_pose(pitch=0.0, speed_scale=0.6)
