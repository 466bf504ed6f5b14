def h_demo_quote_then_cyan_pulse():
    """Say it with a lead-in, wait until the speech is over, then a dimmer cyan pulse that keeps going."""
    say(text="Hello everyone. The demonstration begins in one minute.", wait=True)
    wait(seconds=0.5)
    set_light(color="cyan", pattern="pulse", brightness=0.6)
    wait(seconds=3.0)
