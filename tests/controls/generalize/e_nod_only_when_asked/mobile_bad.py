def e_nod_only_when_asked(lines: int = 3):
    """A nod after every line (wrong: it nods before they ask)."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    for i in range(lines):
        listen(timeout=10.0)
        wait(seconds=1.0)
        tilt_head(angle=0.35, speed=1.2)
        tilt_head(angle=0.0, speed=1.2)
