def b_praise_printer_fix():
    """Stand facing the speaker and listen (wrong: it never shows them any appreciation)."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.6)
    wait(seconds=11.0)
