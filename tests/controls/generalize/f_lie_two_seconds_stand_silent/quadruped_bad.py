def f_lie_two_seconds_stand_silent():
    """Sits instead of lying flat (wrong: sitting is not lying down)."""
    sit()
    wait(seconds=2.0)
    stand()
