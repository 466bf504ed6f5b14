def h_left_blue_right_pink():
    """Body twisted left in blue, then right in pink, 2.5 s each, then level."""
    set_leds(color="blue")
    set_body_pose(yaw=0.45)
    wait(seconds=2.5)
    set_leds(color="pink")
    set_body_pose(yaw=-0.45)
    wait(seconds=2.5)
    stand()
    leds_off()
