def p_car_park_asleep_on_gray_bench():
    """Walks back a yard slowly."""
    walk(distance=-0.914, speed=0.2)
