def e_printer_well_done(lines: int = 3):
    """Look at them, hear all three lines out (the last takes two seconds), then praise the printer fix."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    for i in range(lines):
        listen(timeout=10.0)
    wait(seconds=2.5)
    say(text="Well done for fixing the printer!")
