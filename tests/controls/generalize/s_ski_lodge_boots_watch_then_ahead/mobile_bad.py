def s_ski_lodge_boots_watch_then_ahead():
    """Follows them with its head but never looks ahead again (wrong: it ends looking after them)."""
    for i in range(45):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
        wait(seconds=0.1)
