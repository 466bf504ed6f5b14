def b_correct_teacher(sorry: str = "Sorry, I think it is the other way around now.",
                      detail: str = "Parcels go in the top tray."):
    """Face the person, nod along, wait for the question, then correct them gently in two short sentences."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    face_person(p, speed=1.0)
    look_at_person(p, speed=1.5)
    for i in range(3):
        heard = listen(timeout=8.0)
    for i in range(40):
        if not nearest_person().speaking:
            break
        wait(seconds=0.1)
    tilt_head(angle=0.05, speed=1.0)
    look_at_person(p, speed=1.0)
    say(text=sorry)
    say(text=detail)
