def q_pretend_asleep_five_seconds_lights_off():
    """Drops down and jumps straight back up (wrong: far short of five seconds)."""
    lie_down(speed_scale=1.0)
    wait(seconds=0.5)
    stand(speed_scale=1.0)
