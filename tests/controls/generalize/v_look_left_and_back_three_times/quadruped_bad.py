def v_look_left_and_back_three_times():
    """Turns the whole base left and back (the base must stay still)."""
    for i in range(3):
        rotate(angle=0.6)
        rotate(angle=-0.6)
