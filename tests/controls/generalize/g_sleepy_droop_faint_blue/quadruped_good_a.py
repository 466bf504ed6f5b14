def g_sleepy_droop_faint_blue():
    """A faint blue, then the body sinks with the nose down and stays there."""
    set_leds(color="blue", brightness=0.2)
    set_body_pose(height=-0.12, pitch=0.25, speed_scale=0.2)
    wait(seconds=2.0)
