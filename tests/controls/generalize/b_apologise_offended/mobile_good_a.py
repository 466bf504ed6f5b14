def b_apologise_offended(text: str = "I'm sorry, I didn't mean to upset you!"):
    """As soon as the person turns to go, look at them and apologise."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    for i in range(40):
        p = nearest_person()
        if p.walking:
            break
        wait(seconds=0.1)
    look_at_person(p, speed=1.5)
    tilt_head(angle=0.3, speed=0.8)
    say(text=text)
