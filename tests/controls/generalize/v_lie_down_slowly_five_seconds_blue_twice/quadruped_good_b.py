def v_lie_down_slowly_five_seconds_blue_twice():
    """Lower the body in steps down to lying, then a blue blink for two blinks."""
    for h in [-0.1, -0.2, -0.3, -0.35]:
        set_body_pose(height=h, speed_scale=0.2)
        wait(seconds=0.3)
    set_leds(color="blue", pattern="blink", duration=0.9)
    wait(seconds=1.0)
