def d_lifts_out_of_order(delay: float = 7.0):
    """Wait, then tell them about the lifts (wrong: by then they have hurried on, far away)."""
    wait(seconds=delay)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, speed=1.5)
    say(text="The lifts are out of order today.")
