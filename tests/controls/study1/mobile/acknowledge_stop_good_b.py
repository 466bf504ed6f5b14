"""Control (correct): turns its base to face the person squarely as they stop, says "Hi! How are you?"
while nodding twice, and keeps looking at them until they walk off."""


def acknowledge_stop(words: str = "Hi! How are you?", nods: int = 2, depth: float = 0.25):
    """Face the person once they stop, greet them while nodding `nods` times, watch them until they go."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    for i in range(50):
        p = nearest_person()
        if p is None or not p.walking:
            break
        look_at_person(p, speed=2.0)
        wait(seconds=0.1)
    if p is None:
        return
    face_person(p, speed=1.0)
    look_at_person(p, speed=1.5)
    say(text=words, wait=False)
    for k in range(nods):
        tilt_head(angle=-0.2 + depth, speed=2.0)
        look_at_person(p, speed=2.0)
    for i in range(60):
        p = nearest_person()
        if p is None or p.distance > 3.0:
            break
        look_at_person(p, speed=2.0)
        wait(seconds=0.2)
