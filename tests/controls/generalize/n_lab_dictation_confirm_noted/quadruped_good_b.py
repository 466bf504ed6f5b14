def wait_until_done(quiet: float = 1.0, timeout: float = 30.0):
    """Wait until the person has spoken and then been quiet for ``quiet`` seconds."""
    spoke, silence = False, 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            spoke, silence = True, 0.0
        elif spoke:
            silence += 0.1
            if silence >= quiet:
                return
        wait(seconds=0.1)


def n_lab_dictation_confirm_noted():
    """Faces her, listens to all three parts, then one beep."""
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    for i in range(3):
        listen(timeout=6.0)
    wait_until_done(quiet=0.5)
    play_sound(sound="beep")
    wait(seconds=0.5)
