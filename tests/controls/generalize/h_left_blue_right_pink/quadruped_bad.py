def h_left_blue_right_pink():
    """Left then right, but pink on the left and blue on the right (colours swapped)."""
    set_leds(color="pink")
    set_body_pose(yaw=0.45)
    wait(seconds=2.5)
    set_leds(color="blue")
    set_body_pose(yaw=-0.45)
    wait(seconds=2.5)
    stand()
    leds_off()
