def g_standby_ignore_passerby():
    """Follows them with its head as they pass (wrong: it was not to turn its head towards them)."""
    for i in range(80):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
