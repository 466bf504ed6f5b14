def wait_until_leaving(timeout: float = 10.0):
    """Wait until they leave: watch the person (head only) until they set off and walk away from you.

    timeout: 0.0..30.0 s
    """
    p = nearest_person()
    start = 99.0 if p is None else p.distance
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (p.walking and p.distance > start + 0.3):
            return
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.2)
