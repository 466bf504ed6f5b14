def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def q_snagged_on_cable_ask_for_help():
    """Turns its base to face them and asks for help (wrong: its base can't move)."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    say(text="Help! I'm stuck!")
