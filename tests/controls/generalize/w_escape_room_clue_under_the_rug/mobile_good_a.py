def w_escape_room_clue_under_the_rug():
    """Drives over to the player, then gives the clue."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    say(text="Here's a clue: look under the rug.")
