def v_slow_full_circle_left_ten_seconds_then_green():
    """A slow full circle, but to the right (wrong turning sense)."""
    rotate(angle=-2 * math.pi, speed=0.63)
    set_leds(color="green", duration=0.5)
    wait(seconds=0.8)
