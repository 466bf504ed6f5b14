def t_testing_testing_two_second_pause():
    """Both in one breath (wrong: no pause in between)."""
    say(text="Testing, testing, testing, testing.")
