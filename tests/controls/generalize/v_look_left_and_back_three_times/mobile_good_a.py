def v_look_left_and_back_three_times():
    """Pan the head left and back to the front, three times."""
    for i in range(3):
        pan_head(angle=0.6)
        pan_head(angle=0.0)
