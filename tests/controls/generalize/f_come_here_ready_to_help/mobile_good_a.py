def f_come_here_ready_to_help():
    """When they call, go to them, look at them and offer help in words."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
    look_at_person(person=p)
    say(text="I'm here. How can I help?")
