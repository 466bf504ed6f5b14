def x_right_turn_then_look_left():
    """Drive, turn right, pan the head left."""
    move_forward(distance=0.7)
    rotate(angle=-math.pi / 2)
    pan_head(angle=0.8)
