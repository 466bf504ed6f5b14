def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_opera_cloakroom_ask_for_ticket():
    """Hands over a coat without asking for the ticket (wrong: it never asks)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Here is your coat. Enjoy the rest of your evening.")
