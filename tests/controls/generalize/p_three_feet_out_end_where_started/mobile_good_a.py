def p_three_feet_out_end_where_started():
    """Three feet (0.914 m) out, then reverses the same distance."""
    move_forward(distance=0.9144)
    move_forward(distance=-0.9144)
