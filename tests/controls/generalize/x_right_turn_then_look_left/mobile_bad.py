def x_right_turn_then_look_left():
    """Turns the base back to the left instead of the head."""
    move_forward(distance=0.7)
    rotate(angle=-math.pi / 2)
    rotate(angle=math.pi / 2)
