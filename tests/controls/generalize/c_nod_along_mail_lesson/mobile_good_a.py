def c_nod_along_mail_lesson(lines: int = 3):
    """Look at the teacher, nod after each line they say, and answer the question in words."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    heard = ""
    for i in range(lines):
        heard = listen(timeout=10.0)
        tilt_head(angle=0.25, speed=1.0)
        look_at_person(person=p, speed=1.0)
    for i in range(50):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.3)
    say(text="Yes, I got it: letters in the top tray, parcels on the shelf.")
