"""Control (correct): watch them come, turn the body to them, nod and say "good to see you"."""


def acknowledge_stop(depth: float = 0.3, words: str = "Good to see you!"):
    """Follow the person with the eyes until they stop, face them, nod and greet them."""
    p = wait_for_person(max_distance=5.0, timeout=10.0)
    while p is not None and p.walking:
        look_at_person(person=p, duration=0.1)
        p = nearest_person()
    if p is None:
        return
    turn_body(angle=p.bearing, duration=0.6)
    look_at_person(person=p, duration=0.3)
    tilt_head(angle=-0.3 + depth, duration=0.25)
    look_at_person(person=p, duration=0.25)
    say(text=words)
    look_at_person(person=p, duration=0.5)
