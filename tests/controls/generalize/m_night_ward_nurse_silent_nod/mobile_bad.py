def m_night_ward_nurse_silent_nod():
    """Nods and whispers 'good evening' (wrong: no words)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="Good evening.")
