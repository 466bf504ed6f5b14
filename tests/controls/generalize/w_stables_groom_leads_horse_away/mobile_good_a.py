def w_stables_groom_leads_horse_away():
    """Silently follows them with its head, without moving its base."""
    for i in range(100):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
        wait(seconds=0.1)
