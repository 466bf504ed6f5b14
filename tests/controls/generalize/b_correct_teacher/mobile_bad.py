def b_correct_teacher(text: str = "No, parcels go in the top tray!"):
    """Correct the person as soon as they mention parcels (wrong: it talks over them)."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    look_at_person(p, speed=1.5)
    heard = listen(timeout=8.0)
    heard = listen(timeout=8.0)
    say(text=text)
