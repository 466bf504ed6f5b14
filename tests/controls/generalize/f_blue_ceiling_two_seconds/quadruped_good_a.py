def f_blue_ceiling_two_seconds():
    """Blue on, nose up for two seconds, level again, light off."""
    set_leds(color="blue")
    set_body_pose(pitch=-0.35)
    wait(seconds=2.0)
    set_body_pose()
    leds_off()
