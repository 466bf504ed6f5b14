def d_lost_visitor_with_map():
    """Say hello as soon as it starts and look ahead (wrong: they are still far off, and no offer when they stop)."""
    say(text="Hello there!")
    wait(seconds=6.0)
