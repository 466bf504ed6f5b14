def b_sit_then_lie(pause: float = 1.0):
    """Lie down, then sit up (wrong order: it ends sitting)."""
    lie_down(speed_scale=0.6)
    wait(seconds=pause)
    sit(speed_scale=0.6)
