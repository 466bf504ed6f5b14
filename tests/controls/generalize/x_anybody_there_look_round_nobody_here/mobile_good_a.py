def x_anybody_there_look_round_nobody_here():
    """Ask, pan left, pan right, centre, answer."""
    say(text="Is anybody there?")
    pan_head(angle=1.0)
    pan_head(angle=-1.0)
    look_forward()
    say(text="Nobody here.")
