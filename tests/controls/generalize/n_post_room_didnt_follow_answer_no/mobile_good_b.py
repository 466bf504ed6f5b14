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
    """Watches the colleague throughout, then a slow double shake with the head a little lowered."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is not None:
        look_at_person(person=p)
    wait_until_done(quiet=1.5)
    tilt_head(angle=0.15, speed=1.0)
    for i in range(2):
        pan_head(angle=0.4, speed=1.2)
        pan_head(angle=-0.4, speed=1.2)
    look_forward(speed=1.0)
