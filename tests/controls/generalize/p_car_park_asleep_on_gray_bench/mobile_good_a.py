def p_car_park_asleep_on_gray_bench():
    """Reverses a yard slowly, dark and silent."""
    move_forward(distance=-0.914, speed=0.2)
