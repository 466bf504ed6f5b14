def f_back_up_for_teacher():
    """Once they have stopped, face them and ease back 30 cm."""
    for i in range(80):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            break
        wait(seconds=0.1)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.8)
    walk(distance=-0.3, speed=0.2)
