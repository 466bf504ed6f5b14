def d_say_tour_while_turning():
    """Begin turning right, start the words a moment in, and finish the half turn as they play."""
    rotate(angle=-0.6, speed=0.8)
    say(text="The tour starts over here!", wait=False)
    rotate(angle=-(math.pi - 0.6), speed=0.8)
    wait(seconds=0.5)
