def t_three_120_left_turns_pausing():
    """Slower turns, a stop after each."""
    for i in range(3):
        rotate(angle=2.0944, speed=0.7)
        wait(seconds=0.9)
