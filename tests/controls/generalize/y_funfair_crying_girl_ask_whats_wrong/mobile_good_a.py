def y_funfair_crying_girl_ask_whats_wrong():
    """Stays where it is and asks her what is wrong."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    say(text="Oh dear, what's wrong? Are you lost?")
    wait(seconds=3.0)
