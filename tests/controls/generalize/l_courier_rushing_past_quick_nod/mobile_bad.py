def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def l_courier_rushing_past_quick_nod():
    """Nods, but also chats to them (wrong: no chit-chat)."""
    p = wait_until_near(3.0)
    if p is None:
        return
    say(text="Morning! Busy day, huh?", wait=False)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
