"""Control (correct): greet first in words while looking, then a nod and a happy antenna wiggle."""


def acknowledge_stop(depth: float = 0.35, greeting: str = "Hi! How are you?"):
    """Track the person until they are close and still, say hi, nod and wiggle the antennas."""
    for i in range(100):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, duration=0.1)
            if not p.walking and p.distance < 2.5:
                break
        wait(seconds=0.1)
    say(text=greeting)
    tilt_head(angle=depth - 0.3, duration=0.2)
    look_at_person(person=p, duration=0.2)
    wiggle_antennas(times=2, amplitude=0.3, mirrored=False)
