def p_sit_lie_stand_end_as_you_started():
    """Slower moves, a bit over two seconds in each pose."""
    sit(speed_scale=0.4)
    wait(seconds=2.2)
    lie_down(speed_scale=0.4)
    wait(seconds=2.2)
    stand(speed_scale=0.4)
    wait(seconds=0.5)
