def h_left_blue_right_pink():
    """Blue while looking left 2.5 s, pink while looking right 2.5 s, then ahead and off."""
    set_light(color="blue")
    pan_head(angle=0.7)
    wait(seconds=2.5)
    set_light(color="pink")
    pan_head(angle=-0.7)
    wait(seconds=2.5)
    look_forward()
    lights_off()
