def e_nod_only_when_asked(lines: int = 3):
    """Turn to them as they arrive, stay still through the lesson, nod once the question is over."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    for i in range(lines):
        listen(timeout=10.0)
    wait(seconds=2.0)
    tilt_head(angle=0.35, speed=1.2)
    tilt_head(angle=0.0, speed=1.2)
