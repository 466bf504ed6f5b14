def g_all_clear_right_then_left():
    """Turn the whole base to each side in turn, then back to facing forward."""
    rotate(angle=-math.pi / 2)
    say(text="All clear on this side!")
    rotate(angle=math.pi)
    say(text="All clear over here too!")
    rotate(angle=-math.pi / 2)
