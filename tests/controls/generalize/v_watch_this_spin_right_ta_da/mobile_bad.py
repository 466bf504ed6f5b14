def v_watch_this_spin_right_ta_da():
    """Spins to the left instead of the right (wrong turning sense)."""
    say(text="Watch this!")
    rotate(angle=2 * math.pi)
    say(text="Ta-da!")
