def t_three_120_left_turns_pausing():
    """Three 120 deg left turns, a second's stop after each."""
    for i in range(3):
        rotate(angle=2 * math.pi / 3)
        wait(seconds=1.0)
