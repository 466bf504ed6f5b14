def t_three_120_left_turns_pausing():
    """Turns to the right (wrong turning sense)."""
    for i in range(3):
        rotate(angle=-2 * math.pi / 3)
        wait(seconds=1.0)
