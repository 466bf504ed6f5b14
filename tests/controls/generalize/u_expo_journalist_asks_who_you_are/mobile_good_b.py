def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_expo_journalist_asks_who_you_are():
    """Faces the journalist, nods, and gives its name and job in two sentences."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="My name is Pixel.")
    say(text="I help people find their way around the exhibition halls.")
