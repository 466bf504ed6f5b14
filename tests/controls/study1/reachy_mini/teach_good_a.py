"""Control (correct): face the teacher, nod to each line, say "got it" after the question."""


def teach(depth: float = 0.3, delay: float = 1.5):
    """Look at the teacher once they stop, nod a moment into each line, and answer "Got it!" when asked."""
    p = wait_for_person(max_distance=5.0, timeout=10.0)
    while p is not None and p.walking:
        look_at_person(person=p, duration=0.1)
        p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, duration=0.3)
    for i in range(3):
        wait(seconds=delay)
        tilt_head(angle=-0.35 + depth, duration=0.25)
        look_at_person(person=p, duration=0.25)
        listen(timeout=8.0)
    wait(seconds=1.0)
    say(text="Got it!")
