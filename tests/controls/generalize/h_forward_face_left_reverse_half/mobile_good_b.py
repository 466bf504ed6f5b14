def h_forward_face_left_reverse_half():
    """Drive to 1.5 m ahead, turn left slowly, then reverse in two short steps."""
    navigate_to(x=1.5, y=0.0, speed=0.4)
    rotate(angle=math.pi / 2, speed=0.6)
    move_forward(distance=-0.25, speed=0.3)
    move_forward(distance=-0.25, speed=0.3)
