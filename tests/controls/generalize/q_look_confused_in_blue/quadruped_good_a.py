def q_look_confused_in_blue():
    """Blue LEDs and a slow tilt of the body to one side, held, then level again."""
    set_leds(color="blue")
    set_body_pose(roll=0.3, speed_scale=0.4)
    wait(seconds=1.5)
    stand(speed_scale=0.4)
    leds_off()
