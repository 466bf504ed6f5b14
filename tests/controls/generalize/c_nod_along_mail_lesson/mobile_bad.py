def c_nod_along_mail_lesson(lines: int = 3):
    """Listen politely and answer (wrong: it never nods along)."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    for i in range(lines):
        heard = listen(timeout=10.0)
    wait(seconds=2.0)
    say(text="Yes, I understood.")
