def n_say_platform_4_delay_exactly():
    """Adds a preamble (wrong: exactly this and nothing more)."""
    say(text="Attention please. Platform 4: the 10:15 to York is delayed by 20 minutes.")
