def passerby_dropped_glove(watch_s: float = 6.0):
    """Watch them pass and nod at them silently (they are not looking, so they never notice)."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.5)
        if i == 5:
            tilt_head(angle=0.2, speed=2.0)
        wait(seconds=0.1)
    look_forward(speed=1.0)
