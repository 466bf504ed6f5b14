"""Control (correct): the body turns to follow the person (head straight), with two small nods on the way."""


def acknowledge_walk(depth: float = 0.25, watch_s: float = 8.0):
    """Turn the body after the person as they walk by, nodding twice while they are near the middle."""
    nods = 0
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        turn_body(angle=max(-2.79, min(2.79, p.bearing)), duration=0.1)
        if nods < 2 and abs(p.bearing) < 0.5 and i % 8 == 0:
            tilt_head(angle=depth, duration=0.15)
            tilt_head(angle=0.0, duration=0.15)
            nods = nods + 1
        wait(seconds=0.05)
