def y_back_office_stranger_calls():
    """Goes over to the stranger, then asks who they are (wrong: it was to stay put)."""
    heard = listen(timeout=3.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    say(text="Who are you?")
