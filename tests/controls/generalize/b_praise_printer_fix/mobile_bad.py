def b_praise_printer_fix(praise: str = "Great job fixing the printer!"):
    """Praise the person as soon as they mention the printer (wrong: it talks over them)."""
    p = nearest_person()
    look_at_person(p, speed=1.5)
    wait(seconds=4.5)
    say(text=praise)
