def x_anybody_there_look_round_nobody_here():
    """Ask, look round with the base turning, answer."""
    say(text="Is anybody there?")
    rotate(angle=math.radians(60))
    wait(seconds=0.3)
    rotate(angle=-math.radians(120))
    wait(seconds=0.3)
    rotate(angle=math.radians(60))
    say(text="Nobody here")
