def p_sit_lie_stand_end_as_you_started():
    """Never gets back up: ends lying down."""
    sit()
    wait(seconds=2.0)
    lie_down()
    wait(seconds=2.0)
