def j_passerby_photos_base_still():
    """Turns its whole base to face them and says hello (wrong: the base was not to move)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    face_person(person=p)
    say(text="Hello! Say cheese!")
