def p_three_feet_out_end_where_started():
    """Reads feet as metres: three metres out and back."""
    move_forward(distance=3.0)
    move_forward(distance=-3.0)
