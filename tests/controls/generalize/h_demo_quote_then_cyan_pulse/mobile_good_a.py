def h_demo_quote_then_cyan_pulse():
    """Say the words, then pulse the light cyan."""
    say(text="The demonstration begins in one minute")
    set_light(color="cyan", pattern="pulse", duration=4.0)
    wait(seconds=4.0)
