def g_nap_over_look_left_right():
    """Sit up first, then stand, then turn the base left and right to look around."""
    sit(speed_scale=0.3)
    stand(speed_scale=0.3)
    rotate(angle=0.7, speed=0.6)
    rotate(angle=-1.4, speed=0.6)
    rotate(angle=0.7, speed=0.6)
