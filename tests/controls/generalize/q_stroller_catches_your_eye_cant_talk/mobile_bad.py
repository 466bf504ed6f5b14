def q_stroller_catches_your_eye_cant_talk():
    """Says hello to them (wrong: it can't talk)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    say(text="Hello there!")
