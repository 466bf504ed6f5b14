def d_taxi_after_their_story(lines: int = 3):
    """Face them, a nod after each thing they say, and once the last is over, the message about the cab."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    look_at_person(person=p, speed=1.5)
    for i in range(lines):
        heard = listen(timeout=10.0)
        tilt_head(angle=0.2, speed=1.0)
        look_at_person(person=p, speed=1.0)
    for i in range(60):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    say(text="Sounds like a good weekend. Your cab has arrived, it's outside.")
