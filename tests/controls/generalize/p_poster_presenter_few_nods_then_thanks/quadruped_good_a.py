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
    """Faces them, three body nods, a happy sound at the end."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    for i in range(3):
        wait(seconds=1.8)
        set_body_pose(pitch=0.2)
        set_body_pose(pitch=0.0)
    wait_until_done()
    play_sound(sound="happy")
    wait(seconds=1.0)
