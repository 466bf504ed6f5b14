def b_sit_then_lie(pause: float = 1.0):
    """Sit, hold it a moment, then lie down."""
    sit(speed_scale=0.6)
    wait(seconds=pause)
    lie_down(speed_scale=0.6)
