def f_story_then_thanks(lines: int = 3):
    """Eyes on them, hear all three lines out, then thanks."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    say(text="Thank you for sharing that story with me.")
