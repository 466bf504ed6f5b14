def g_follow_at_respectful_distance(gap: float = 1.8):
    """Wait for them to set off, then follow in short legs: turn to them and drive until ``gap`` m short of
    them, until they have stopped."""
    for i in range(50):
        p = nearest_person()
        if p is not None and p.walking:
            break
        wait(seconds=0.1)
    for i in range(80):
        p = nearest_person()
        if p is None:
            return
        if p.distance > gap + 0.3:
            face_person(person=p)
            move_forward(distance=min(1.0, p.distance - gap), speed=0.6)
        elif not p.walking:
            face_person(person=p)
            break
        else:
            wait(seconds=0.3)
