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


def n_post_room_didnt_follow_answer_no():
    """Listens until the question, waits for it to end, then shakes its head."""
    for i in range(5):
        heard = listen(timeout=10.0)
        if "?" in heard or heard == "":
            break
    wait_until_done(quiet=0.5)
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    pan_head(angle=0.0)
