def h_left_blue_right_pink():
    """Looks right first with blue, then left with pink (wrong order of sides)."""
    set_light(color="blue")
    pan_head(angle=-0.7)
    wait(seconds=2.5)
    set_light(color="pink")
    pan_head(angle=0.7)
    wait(seconds=2.5)
    look_forward()
    lights_off()
