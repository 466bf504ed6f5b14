def h_demo_quote_then_cyan_pulse():
    """Starts the cyan pulse before speaking (wrong: only once the words are over)."""
    set_light(color="cyan", pattern="pulse", duration=4.0)
    say(text="The demonstration begins in one minute")
    wait(seconds=2.0)
