def e_printer_well_done():
    """Praise them as soon as the printer comes up (wrong: it talks over them)."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    listen(timeout=10.0)
    listen(timeout=10.0)
    say(text="Well done for fixing the printer!")
