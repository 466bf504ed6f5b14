def b_praise_printer_fix(praise: str = "Well done! Fixing the printer is a great job.", nod_depth: float = 0.2):
    """Look at the speaker, nod now and then while they talk, and praise them once they have finished."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    base = -0.25
    for i in range(3):
        heard = listen(timeout=6.0)
        tilt_head(angle=base + nod_depth, speed=1.5)
        look_at_person(p, speed=1.5)
    for i in range(30):
        if not nearest_person().speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.3)
    say(text=praise)
