def p_sit_lie_stand_end_as_you_started():
    """Sits 2 s, lies 2 s, stands."""
    sit()
    wait(seconds=2.0)
    lie_down()
    wait(seconds=2.0)
    stand()
