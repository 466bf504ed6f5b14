def p_bakery_regular_hurried_goodbye():
    """Says goodbye far too late, once they've gone."""
    wait(seconds=8.0)
    say(text="Goodbye!")
