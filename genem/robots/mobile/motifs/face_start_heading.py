def face_start_heading(speed: float = 1.0):
    """Face forward again: turn on the spot back to the way you first faced, the head centred (undo any turning).

    speed: 0.2..1.5 rad/s
    """
    face_heading(heading=0.0, speed=speed)
    look_forward(speed=1.5)
