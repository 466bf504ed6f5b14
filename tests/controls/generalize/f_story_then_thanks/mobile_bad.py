def f_story_then_thanks(lines: int = 3):
    """A 'wow' after each of their lines (wrong: it was not to say a word until they finished)."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    for i in range(lines):
        listen(timeout=10.0)
        for j in range(100):
            p = nearest_person()
            if p is None or not p.speaking:
                break
            wait(seconds=0.1)
        say(text="Wow.")
    say(text="Thank you for sharing that story.")
