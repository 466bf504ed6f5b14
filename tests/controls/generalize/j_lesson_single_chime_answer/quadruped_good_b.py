def j_lesson_single_chime_answer(lines: int = 3):
    """Turns to face them as they arrive, hears the lines out, then a chime."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is not None:
        face_person(person=p)
    for i in range(lines):
        listen(timeout=15.0)
    for i in range(30):
        p = nearest_person()
        if p is not None and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
