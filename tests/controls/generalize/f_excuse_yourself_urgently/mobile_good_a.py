def f_excuse_yourself_urgently():
    """At once: look at them, excuse itself, turn round and go."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    say(text="Sorry, I have to go, I'm needed elsewhere.")
    look_forward()
    rotate(angle=math.pi)
    move_forward(distance=1.5)
