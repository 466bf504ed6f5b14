def t_testing_testing_two_second_pause():
    """A slightly shorter pause and different punctuation."""
    say(text="Testing... testing!")
    wait(seconds=1.8)
    say(text="Testing, testing!")
