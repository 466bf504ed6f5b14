def d_on_my_way_then_go():
    """Hear the call, reply, and only then drive over."""
    heard = listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    say(text="On my way!")
    navigate_to_person(person=p, distance=1.0, speed=0.4, timeout=15.0)
