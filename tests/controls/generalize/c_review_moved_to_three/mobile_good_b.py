def c_review_moved_to_three():
    """Follow them with the head as they arrive; once they stand still, face them, nod and tell them."""
    for i in range(100):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.0)
        if not p.walking and p.distance < 2.5:
            break
        wait(seconds=0.1)
    face_person(person=p, speed=1.0)
    look_at_person(person=p, speed=2.0)
    say(text="Just so you know, the design review is now at three.")
    tilt_head(angle=0.1, speed=1.0)
    look_at_person(person=p, speed=1.0)
