def v_watch_this_spin_right_ta_da():
    """The words, one full clockwise spin, then the flourish."""
    say(text="Watch this!")
    rotate(angle=-2 * math.pi)
    say(text="Ta-da!")
