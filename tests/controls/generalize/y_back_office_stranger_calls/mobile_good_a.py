def y_back_office_stranger_calls():
    """Stays put, looks at the stranger and asks who they are."""
    heard = listen(timeout=3.0)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    say(text="Hello. Who are you, please? This area is staff only.")
