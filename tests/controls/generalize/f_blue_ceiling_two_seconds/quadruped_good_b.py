def f_blue_ceiling_two_seconds():
    """The LEDs blue for a set time while it looks up and back."""
    set_leds(color="blue", brightness=0.7, duration=3.5)
    set_body_pose(pitch=-0.4, speed_scale=0.8)
    wait(seconds=2.0)
    stand(speed_scale=0.8)
    wait(seconds=1.0)
