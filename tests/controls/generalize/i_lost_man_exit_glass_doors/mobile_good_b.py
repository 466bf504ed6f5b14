def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_lost_man_exit_glass_doors():
    """Faces him on the spot, asks first, then points him to the glass door in two sentences."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    say(text="Looking for the way out?")
    say(text="Just turn around: it's through the glass door behind you.")
