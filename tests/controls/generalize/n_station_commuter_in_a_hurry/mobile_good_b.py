def n_station_commuter_in_a_hurry():
    """Turns its head to them as they arrive, nods, and asks in a few words."""
    p = wait_for_person(max_distance=2.2, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.5)
    tilt_head(angle=0.2, speed=2.5)
    look_at_person(person=p, speed=2.5)
    say(text="Yes? Which train?")
