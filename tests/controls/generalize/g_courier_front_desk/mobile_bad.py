def g_courier_front_desk():
    """Says it straight away, while they are still on their way (wrong: before they have stopped, far off)."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    say(text="Please leave it at the front desk.")
    wait(seconds=6.0)
