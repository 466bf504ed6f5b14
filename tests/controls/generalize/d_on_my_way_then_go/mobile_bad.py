def d_on_my_way_then_go():
    """Set off at once, saying the words as it drives (wrong: it goes before it has answered)."""
    p = nearest_person()
    if p is None:
        return
    say(text="On my way!", wait=False)
    navigate_to_person(person=p, distance=1.0, speed=0.6, timeout=15.0)
