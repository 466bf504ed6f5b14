def f_come_here_ready_to_help():
    """Offers help from across the room and then drives over in silence (wrong: not once it is there)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    say(text="Coming! How can I help?")
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
