def y_pub_quiz_team_calls_you_over():
    """Goes over, looks at them, and asks which question they are arguing about."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, speed=0.4)
    look_at_person(person=p)
    say(text="I'm here to help. Which question are you arguing about?")
