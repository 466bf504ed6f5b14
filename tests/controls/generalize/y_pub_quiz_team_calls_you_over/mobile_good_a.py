def y_pub_quiz_team_calls_you_over():
    """Goes over to the team and, once there, asks what the question was."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    say(text="Hello! What was the question?")
