def t_testing_testing_two_second_pause():
    """The phrase, two seconds of silence, the phrase again."""
    say(text="Testing, testing.")
    wait(seconds=2.0)
    say(text="Testing, testing.")
