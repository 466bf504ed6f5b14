def x_right_turn_then_look_left():
    """Looks to the right."""
    walk(distance=0.7)
    rotate(angle=-math.pi / 2)
    set_body_pose(yaw=-0.45)
