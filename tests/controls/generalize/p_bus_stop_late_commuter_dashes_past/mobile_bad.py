def p_bus_stop_late_commuter_dashes_past():
    """Holds her up with small talk as she passes."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    say(text="Good morning! Lovely day for it, isn't it? Where are you off to?")
