def inspect_thing_at_their_feet(stop_at: float = 1.0, look_down: float = 0.6, look_s: float = 2.0):
    """When called, drive over, look down at the floor in front of them for a while, then back up at them."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    navigate_to_person(person=p, distance=stop_at, speed=0.5, timeout=15.0)
    tilt_head(angle=look_down, speed=1.0)
    wait(seconds=look_s)
    look_at_person(person=p, speed=1.0)
