def keep_looking_down(degrees: float = 15.0):
    """Keep looking down: lower the nose to the floor and leave it there for the steps after (look_ahead undoes it).

    degrees: 5..22 deg
    """
    set_body_pose(pitch=math.radians(degrees), speed_scale=0.6)
