def w_night_guard_yawning_coffee_break():
    """Looks at the guard while they talk, then suggests a cup of tea and a rest."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait(seconds=11.0)
    say(text="Maybe grab a cup of tea and rest for a bit?")
