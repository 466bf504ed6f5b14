def q_pretend_asleep_five_seconds_lights_off():
    """Sinks low with its nose down, dozing, and stays there five seconds."""
    set_body_pose(height=-0.25, pitch=0.2, speed_scale=0.5)
    wait(seconds=5.0)
