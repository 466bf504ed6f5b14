def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def wait_until_done(quiet_s: float = 2.0, timeout: float = 20.0):
    """Return the person once they have talked and then been quiet for quiet_s seconds (or after timeout)."""
    heard = False
    quiet = 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0.0
        elif heard:
            quiet = quiet + 0.1
            if quiet >= quiet_s:
                return p
        wait(seconds=0.1)
    return nearest_person()


def p_poster_presenter_few_nods_then_thanks():
    """Thanks them in the middle of their talk."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(2):
        wait(seconds=1.5)
        tilt_head(angle=0.1)
        look_at_person(person=p)
    say(text="Thank you, that's great!")
    wait_until_done()
