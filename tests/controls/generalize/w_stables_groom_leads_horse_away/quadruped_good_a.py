def w_stables_groom_leads_horse_away():
    """Quietly turns on the spot to keep them in view."""
    for i in range(30):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=0.5)
        wait(seconds=0.4)
