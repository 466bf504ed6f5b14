def c_lie_five_seconds_get_up(seconds: float = 5.0):
    """Lie down, wait five seconds, stand up."""
    lie_down(speed_scale=0.6)
    wait(seconds=seconds)
    stand(speed_scale=0.6)
