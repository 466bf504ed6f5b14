"""Control (wrong): nods along but talks over the speaker."""


def attention(depth: float = 0.25, words: str = "Uh-huh, yes, I see, go on!"):
    """Look at them, nod, and keep chiming in while they speak."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, duration=0.5)
    for i in range(3):
        wait(seconds=1.5)
        say(text=words)
        tilt_head(angle=-0.4 + depth, duration=0.25)
        look_at_person(person=p, duration=0.25)
