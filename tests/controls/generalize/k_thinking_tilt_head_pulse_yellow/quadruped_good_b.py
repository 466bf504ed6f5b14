def k_thinking_tilt_head_pulse_yellow():
    """A roll and a slight twist, with a yellow pulse of three seconds."""
    set_leds(color="yellow", pattern="pulse", duration=3.0)
    set_body_pose(roll=-0.3, yaw=0.2, speed_scale=0.4)
    wait(seconds=2.5)
    set_body_pose(speed_scale=0.4)
