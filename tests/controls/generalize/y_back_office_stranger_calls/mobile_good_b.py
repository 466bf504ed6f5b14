def y_back_office_stranger_calls():
    """Turns on the spot to face them, glows yellow and asks their name."""
    heard = listen(timeout=3.0)
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    set_light(color="yellow", duration=3.0)
    say(text="Sorry, this office is for staff only. May I ask your name?")
