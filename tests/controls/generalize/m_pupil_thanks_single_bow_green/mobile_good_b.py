def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_pupil_thanks_single_bow_green():
    """Turns to face them, a slow deep bow first, then a green pulse and a 'you're welcome'."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    tilt_head(angle=0.5, speed=0.6)
    tilt_head(angle=0.0, speed=0.6)
    set_light(color="green", pattern="pulse", duration=2.5)
    say(text="You're welcome!")
    wait(seconds=1.5)
