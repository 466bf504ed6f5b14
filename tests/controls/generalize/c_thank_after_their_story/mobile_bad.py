def c_thank_after_their_story():
    """Thank them (wrong: it cuts in while they are still talking)."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    wait(seconds=5.0)
    say(text="Thanks for sharing!")
