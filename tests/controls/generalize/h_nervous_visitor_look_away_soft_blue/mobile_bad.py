def h_nervous_visitor_look_away_soft_blue():
    """A soft blue light, but it looks straight at them (wrong: it was to look away)."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    set_light(color="blue", brightness=0.4)
    for i in range(80):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p)
        wait(seconds=0.1)
