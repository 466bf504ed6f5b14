def v_look_left_and_back_three_times():
    """Wider, slower looks with a short hold each time, ending with look_forward."""
    for i in range(3):
        pan_head(angle=1.0, speed=1.2)
        wait(seconds=0.4)
        look_forward(speed=1.2)
        wait(seconds=0.2)
