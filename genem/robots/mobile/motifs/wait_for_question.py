def wait_for_question(timeout: float = 15.0):
    """Wait for their question: listen, watching the person, until they have asked you something (a line ending in '?').

    timeout: 1.0..60.0 s
    """
    for i in range(int(timeout / 0.5)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
        heard = listen(timeout=0.5)
        if "?" in heard:
            break
    for i in range(int(timeout / 0.2)):  # the question asked, let them finish it
        p = nearest_person()
        if p is None or not p.speaking:
            return
        wait(seconds=0.2)
