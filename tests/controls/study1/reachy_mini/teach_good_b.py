"""Control (correct): the body faces the teacher; nods; after the question a nod and a happy sound."""


def teach(depth: float = 0.25, delay: float = 1.0):
    """Face the teacher with the body, nod a moment into each line, then nod and play a happy sound."""
    p = wait_for_person(max_distance=5.0, timeout=10.0)
    while p is not None and p.walking:
        turn_body(angle=p.bearing, duration=0.1)
        p = nearest_person()
    if p is None:
        return
    turn_body(angle=p.bearing, duration=0.3)
    look_at_person(person=p, duration=0.3)
    for i in range(3):
        wait(seconds=delay)
        tilt_head(angle=-0.35 + depth, duration=0.2)
        look_at_person(person=p, duration=0.2)
        listen(timeout=8.0)
    wait(seconds=2.0)
    play_sound(sound="happy")
