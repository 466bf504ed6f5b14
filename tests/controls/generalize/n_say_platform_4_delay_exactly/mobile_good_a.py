def n_say_platform_4_delay_exactly():
    """Says the sentence as given."""
    say(text="Platform 4: the 10:15 to York is delayed by 20 minutes.")
