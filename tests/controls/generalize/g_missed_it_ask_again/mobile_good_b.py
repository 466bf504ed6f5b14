def g_missed_it_ask_again():
    """Face them and listen until a few seconds pass with nothing new and nobody speaking, then a confused tilt
    and the question."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(10):
        heard = listen(timeout=3.0)
        p = nearest_person()
        if p is None or (heard == "" and not p.speaking):
            break
    tilt_head(angle=-0.1, speed=1.0)
    say(text="Pardon? Would you mind repeating the last bit? The air conditioning drowned it out.")
    if p is not None:
        look_at_person(person=p)
