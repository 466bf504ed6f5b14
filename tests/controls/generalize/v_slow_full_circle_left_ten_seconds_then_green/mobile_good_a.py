def v_slow_full_circle_left_ten_seconds_then_green():
    """A full left turn at 0.63 rad/s (about 10 s), then one green flash."""
    rotate(angle=2 * math.pi, speed=0.63)
    set_light(color="green", duration=0.5)
    wait(seconds=0.8)
