def d_taxi_after_their_story():
    """Look at them and tell them about the taxi straight away (wrong: it talks over them)."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    wait(seconds=1.0)
    say(text="Your taxi is waiting outside.")
    wait(seconds=8.0)
