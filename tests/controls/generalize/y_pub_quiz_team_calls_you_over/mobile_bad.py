def y_pub_quiz_team_calls_you_over():
    """Asks what the question was from across the room, then goes over (wrong: asks before it is there)."""
    p = nearest_person()
    if p is None:
        return
    say(text="What was the question?")
    navigate_to_person(person=p, distance=1.0)
