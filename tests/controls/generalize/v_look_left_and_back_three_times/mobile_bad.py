def v_look_left_and_back_three_times():
    """Only two looks to the left (wrong count)."""
    for i in range(2):
        pan_head(angle=0.6)
        pan_head(angle=0.0)
