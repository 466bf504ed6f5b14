def n_say_platform_4_delay_exactly():
    """Says it in two breaths, looking ahead with a steady head."""
    look_forward()
    say(text="Platform 4,")
    say(text="the 10:15 to York is delayed by 20 minutes.")
