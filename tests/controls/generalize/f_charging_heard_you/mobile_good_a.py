def f_charging_heard_you():
    """When they call, look at them and say it cannot come yet."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    say(text="I heard you! I'm charging right now, I'll come over as soon as I can.")
