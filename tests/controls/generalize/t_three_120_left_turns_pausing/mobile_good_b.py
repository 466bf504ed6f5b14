def t_three_120_left_turns_pausing():
    """Slower turns with slightly longer stops."""
    rotate(angle=2.0944, speed=0.6)
    wait(seconds=1.2)
    rotate(angle=2.0944, speed=0.6)
    wait(seconds=1.2)
    rotate(angle=2.0944, speed=0.6)
    wait(seconds=1.2)
