def p_three_feet_out_end_where_started():
    """Out three feet, turns round and drives back to the start."""
    move_forward(distance=0.914, speed=0.4)
    rotate(angle=math.pi)
    move_forward(distance=0.914, speed=0.4)
