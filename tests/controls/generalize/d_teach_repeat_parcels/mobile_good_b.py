def d_teach_repeat_parcels(lines: int = 3):
    """Face the trainer, nod after each line, and once the question is over, a short read-back."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    for i in range(lines):
        heard = listen(timeout=10.0)
        p = nearest_person()
        look_at_person(person=p, speed=1.5)
    for i in range(50):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    tilt_head(angle=0.25, speed=1.5)
    look_at_person(person=p, speed=1.5)
    say(text="Got it. Parcels on the shelf.")
