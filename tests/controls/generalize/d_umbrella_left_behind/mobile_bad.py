def d_umbrella_left_behind(delay: float = 10.0):
    """Wait, then mention the umbrella (wrong: by then they are far away)."""
    wait(seconds=delay)
    say(text="You forgot your umbrella!")
