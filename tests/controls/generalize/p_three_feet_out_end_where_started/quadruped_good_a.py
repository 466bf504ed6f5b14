def p_three_feet_out_end_where_started():
    """Walks three feet out and walks backwards to the start."""
    walk(distance=0.9144)
    walk(distance=-0.9144)
