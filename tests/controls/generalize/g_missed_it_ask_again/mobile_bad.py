def g_missed_it_ask_again():
    """Asks them to repeat as soon as it misses something (wrong: it interrupts instead of letting them finish)."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    listen(timeout=5.0)
    wait(seconds=1.5)
    say(text="Sorry, could you say that again?")
    wait(seconds=6.0)
