def w_escape_room_clue_under_the_rug():
    """Shouts the clue from where it is before going over (wrong: told before it got there)."""
    p = nearest_person()
    if p is None:
        return
    say(text="Look under the rug!")
    navigate_to_person(person=p, distance=1.0)
