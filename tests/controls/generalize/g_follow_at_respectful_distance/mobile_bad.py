def g_follow_at_respectful_distance():
    """Watches them go from where it stands (wrong: it was to follow them)."""
    for i in range(160):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p)
        wait(seconds=0.1)
