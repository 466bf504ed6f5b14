def d_two_metres_left_another_half():
    """Two metres, a quarter turn, half a metre (wrong: it turns right)."""
    move_forward(distance=2.0, speed=0.5)
    rotate(angle=-math.pi / 2, speed=1.0)
    move_forward(distance=0.5, speed=0.5)
