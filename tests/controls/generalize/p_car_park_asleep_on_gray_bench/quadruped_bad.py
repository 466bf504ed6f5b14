def p_car_park_asleep_on_gray_bench():
    """Backs off only a foot."""
    walk(distance=-0.3, speed=0.2)
