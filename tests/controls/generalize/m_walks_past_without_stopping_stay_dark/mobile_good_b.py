def m_walks_past_without_stopping_stay_dark():
    """Checks once a second whether anyone has stopped nearby; nobody does, so nothing at all."""
    for i in range(9):
        for p in get_people():
            if not p.walking and p.distance < 2.0:
                say(text="Hello there!")
                return
        wait(seconds=1.0)
