def comfort(text: str = "It's okay. I'm here for you."):
    """Comfort: console someone who is sad or upset (a soft look, the head leans in gently, a slow nod, kind words).

    text: text
    """
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, duration=1.0)
    set_antennas(left=0.4, right=0.4, duration=1.0)
    roll_head(angle=0.2, duration=0.8)
    tilt_head(angle=0.2, duration=0.8)
    say(text=text)
    roll_head(angle=0.0, duration=0.8)
    tilt_head(angle=0.0, duration=0.8)
    set_antennas(duration=0.6)
