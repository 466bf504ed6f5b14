def keep_looking_up(degrees: float = 15.0):
    """Keep looking up: raise the nose and leave it there for the steps after (look_ahead undoes it).

    degrees: 5..22 deg
    """
    set_body_pose(pitch=-math.radians(degrees), speed_scale=0.6)
