def u_library_loud_caller():
    """Goes over and offers help but never mentions the noise (wrong: no reminder)."""
    p = nearest_person()
    if p is None:
        return
    say(text="Coming!")
    navigate_to_person(person=p, distance=1.0)
    say(text="How can I help you?")
