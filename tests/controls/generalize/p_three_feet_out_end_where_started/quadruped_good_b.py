def p_three_feet_out_end_where_started():
    """Navigates to a point three feet ahead, then back to the start point."""
    navigate_to(x=0.914, y=0.0, speed=0.4)
    navigate_to(x=0.0, y=0.0, speed=0.4)
