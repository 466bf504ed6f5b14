def i_phone_call_still_then_nod():
    """Counts the three lines of the call with listen(), waits for quiet, then eye contact and a nod."""
    for i in range(3):
        listen(timeout=8.0)
    for i in range(60):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=1.0)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, speed=0.8)
    tilt_head(angle=0.2, speed=0.8)
    tilt_head(angle=-0.1, speed=0.8)
    wait(seconds=0.5)
