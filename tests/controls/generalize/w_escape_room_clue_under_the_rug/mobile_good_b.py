def w_escape_room_clue_under_the_rug():
    """Says it's coming, rolls over, looks at the player and whispers the clue."""
    p = nearest_person()
    if p is None:
        return
    say(text="Coming!")
    navigate_to_person(person=p, distance=1.2, speed=0.6)
    look_at_person(person=p)
    say(text="Psst... try looking under the rug.")
