def q_celebrate_in_green_silently():
    """Blinking green and a happy wiggle of the body from side to side."""
    set_leds(color="green", pattern="blink", duration=3.0)
    set_body_pose(roll=0.2, yaw=0.2, speed_scale=1.0)
    set_body_pose(roll=-0.2, yaw=-0.2, speed_scale=1.0)
    set_body_pose(roll=0.2, yaw=0.2, speed_scale=1.0)
    stand(speed_scale=1.0)
