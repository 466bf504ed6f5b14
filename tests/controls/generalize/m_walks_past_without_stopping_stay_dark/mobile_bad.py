def m_walks_past_without_stopping_stay_dark():
    """Says hello as soon as they come near, though they never stop (wrong: stay quiet)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is not None:
        look_at_person(person=p)
        say(text="Hello! Nice to see you.")
