def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_lab_break_room_follow_up_question():
    """Listens to all three lines with its eyes on them, then asks what was wrong with it."""
    p = wait_until_speaking()
    if p is not None:
        look_at_person(person=p)
    for i in range(3):
        listen(timeout=6.0)
    wait(seconds=1.5)
    say(text="That sounds like a busy day. What was wrong with it?")
