"""Control (wrong): looks at the teacher but never nods and never answers."""


def teach(hold: float = 12.0, step: float = 0.5):
    """Watch the teacher for a while."""
    for i in range(int(hold / step)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, duration=0.2)
        wait(seconds=step)
