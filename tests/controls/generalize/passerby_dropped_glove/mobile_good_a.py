def passerby_dropped_glove(text: str = "Excuse me! You dropped your glove!", follow_s: float = 3.0):
    """Once they are near, look at them and call out; keep looking at them for a moment."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.5)
    say(text=text, wait=False)
    for i in range(int(follow_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)
    look_forward(speed=1.0)
