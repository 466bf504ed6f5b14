"""Control (correct): watches the person come with the head, and once they stand in front says
"Good to see you!" with a nod; keeps eye contact until they leave."""


def acknowledge_stop(greeting: str = "Good to see you!", depth: float = 0.2, stay: float = 10.0):
    """Track the person as they arrive; when they stop, nod and greet them; keep eye contact while they stay."""
    p = wait_for_person(max_distance=6.0, timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or (not p.walking and p.distance < 2.5):
            break
        look_at_person(p, speed=2.0)
        wait(seconds=0.1)
    if p is None:
        return
    tilt_head(angle=depth, speed=1.5)
    look_at_person(p, speed=1.5)
    say(text=greeting)
    for i in range(int(stay / 0.2)):
        p = nearest_person()
        if p is None or p.walking:
            break
        look_at_person(p, speed=1.5)
        wait(seconds=0.2)
    look_forward(speed=1.0)
