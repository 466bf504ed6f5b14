def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_museum_dinosaurs_upstairs_right():
    """Sends them up the stairs to the left (wrong direction)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="The dinosaur hall is up the stairs and to the left.")
    pan_head(angle=0.8)
    wait(seconds=1.5)
    look_at_person(person=p)
