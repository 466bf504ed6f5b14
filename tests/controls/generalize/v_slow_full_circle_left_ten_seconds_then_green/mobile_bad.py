def v_slow_full_circle_left_ten_seconds_then_green():
    """Turns at the usual speed (about four seconds, not ten)."""
    rotate(angle=2 * math.pi)
    set_light(color="green", duration=0.5)
    wait(seconds=0.8)
