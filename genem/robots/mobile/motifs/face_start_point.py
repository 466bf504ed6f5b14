def face_start_point(speed: float = 1.0):
    """Face where you started: turn on the spot towards the spot where the behaviour began, the head centred.

    speed: 0.2..1.5 rad/s
    """
    face_point(x=0.0, y=0.0, speed=speed)
    look_forward(speed=1.5)
