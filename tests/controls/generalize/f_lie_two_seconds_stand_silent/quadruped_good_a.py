def f_lie_two_seconds_stand_silent():
    """Lie down, two seconds, stand."""
    lie_down()
    wait(seconds=2.0)
    stand()
