def inspect_thing_at_their_feet(stop_at: float = 1.0):
    """Drive over and keep eye contact with them (it never looks at the thing on the floor)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    navigate_to_person(person=p, distance=stop_at, speed=0.5, timeout=15.0)
    look_at_person(person=p, speed=1.0)
    say(text="What is it?")
    wait(seconds=2.0)
