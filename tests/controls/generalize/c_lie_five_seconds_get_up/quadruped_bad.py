def c_lie_five_seconds_get_up():
    """Lie down and get back up (wrong: it stays down for one second only)."""
    lie_down(speed_scale=0.6)
    wait(seconds=1.0)
    stand(speed_scale=0.6)
