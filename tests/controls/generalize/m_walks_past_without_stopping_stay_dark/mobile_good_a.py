def m_walks_past_without_stopping_stay_dark():
    """Watches for someone stopping; they only walk past, so it just follows them with its eyes, silently."""
    for i in range(80):
        p = nearest_person()
        if p is not None:
            if not p.walking and p.distance < 2.0:
                say(text="Hi! How are you?")
                return
            look_at_person(person=p)
        wait(seconds=0.1)
