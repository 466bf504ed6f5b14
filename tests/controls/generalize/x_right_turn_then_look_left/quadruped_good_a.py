def x_right_turn_then_look_left():
    """Walk, turn right, twist the body left."""
    walk(distance=0.7)
    rotate(angle=-math.pi / 2)
    set_body_pose(yaw=0.45)
