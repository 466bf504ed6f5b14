def comfort(text: str = "It's okay. I'm here for you.", color: str = "blue"):
    """Comfort: console someone who is sad or upset (come a little closer, a calm soft light, a gentle nod, kind words).

    text: text
    color: colour
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=0.6)
        look_at_person(person=p, speed=1.0)
    set_light(color=color, pattern="pulse", brightness=0.4, duration=5.0)
    tilt_head(angle=0.2, speed=0.6)
    say(text=text)
    if p is not None:
        look_at_person(person=p, speed=1.0)
