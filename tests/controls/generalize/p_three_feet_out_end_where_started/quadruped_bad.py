def p_three_feet_out_end_where_started():
    """Goes three feet but never comes back."""
    walk(distance=0.9144)
