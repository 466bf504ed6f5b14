"""Control (correct): eye contact with nods every two seconds while they talk."""


def attention(depth: float = 0.25, every: float = 2.0):
    """Look at the speaker and nod every `every` seconds for ten seconds."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, duration=0.5)
    for i in range(5):
        wait(seconds=every - 0.5)
        tilt_head(angle=-0.4 + depth, duration=0.25)
        look_at_person(person=p, duration=0.25)
