def let_them_finish(quiet_s: float = 1.5, timeout_s: float = 20.0, still: bool = False):
    """Let them finish: wait until the person is done talking, listening without interrupting (eye contact kept).

    quiet_s: 0.5..5.0 s
    timeout_s: 1.0..60.0 s
    With still, wait without moving at all (not even to look at them).
    """
    quiet = 0.0
    for i in range(int(timeout_s / 0.2)):
        p = nearest_person()
        if p is None:
            return
        if not still:
            look_at_person(person=p, speed=2.0)
        if p.speaking:
            quiet = 0.0
        else:
            quiet = quiet + 0.2
        if quiet >= quiet_s:
            return
        wait(seconds=0.2)
