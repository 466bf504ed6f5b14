def p_car_park_asleep_on_gray_bench():
    """Backs off but shows a soft blue light."""
    set_light(color="blue", brightness=0.2)
    move_forward(distance=-0.914, speed=0.2)
