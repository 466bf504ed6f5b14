def p_car_park_asleep_on_gray_bench():
    """Backs off in two slow steps."""
    move_forward(distance=-0.5, speed=0.15)
    move_forward(distance=-0.45, speed=0.15)
    wait(seconds=1.0)
