def d_say_tour_while_turning(text: str = "The tour starts over here"):
    """Say the words, then turn round (wrong: one after the other, not while turning)."""
    say(text=text)
    rotate(angle=math.pi, speed=1.0)
