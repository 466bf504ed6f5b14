def p_car_park_asleep_on_gray_bench():
    """Steps back 0.8 m with translate."""
    translate(forward=-0.8, speed=0.2)
    wait(seconds=1.0)
