def t_three_120_left_turns_pausing():
    """One continuous full turn (wrong: no stops)."""
    rotate(angle=2 * math.pi)
    wait(seconds=1.0)
