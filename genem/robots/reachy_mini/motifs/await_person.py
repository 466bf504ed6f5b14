def await_person(max_distance: float = 3.0, timeout: float = 10.0):
    """Await the person: wait until someone is near and as close as they will come (stopped, or no nearer), then face them.

    max_distance: 0.5..10.0 m
    timeout: 0.0..30.0 s
    """
    p = wait_for_person(max_distance=max_distance, timeout=timeout)
    last = 99.0
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or not p.walking or p.distance >= last:
            break
        last = p.distance
        wait(seconds=0.2)
    if p is not None:
        turn_body(angle=max(-2.79, min(2.79, p.bearing)), duration=0.8)
        look_at_person(person=p, duration=0.5)
