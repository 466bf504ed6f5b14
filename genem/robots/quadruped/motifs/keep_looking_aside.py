def keep_looking_aside(side: str = "left", degrees: float = 45.0):
    """Keep looking aside: turn on the spot to face one side, staying so for the steps after (stop_looking_aside undoes it).

    side: side
    degrees: 10..180 deg
    """
    # the whole body turns (not a twist of the body on its legs): a nod or bow after it, which levels the body,
    # keeps looking that way
    sign = 1.0 if side == "left" else -1.0
    rotate(angle=sign * math.radians(degrees), speed=1.2)
