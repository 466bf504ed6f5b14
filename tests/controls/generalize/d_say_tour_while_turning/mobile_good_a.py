def d_say_tour_while_turning(text: str = "The tour starts over here"):
    """Start speaking without waiting, and turn round while the words play."""
    say(text=text, wait=False)
    rotate(angle=math.pi, speed=1.0)
