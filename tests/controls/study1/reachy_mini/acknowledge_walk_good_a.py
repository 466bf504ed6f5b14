"""Control (correct): follow the passer-by with the eyes and give one nod as they cross the middle."""


def acknowledge_walk(depth: float = 0.3, watch_s: float = 8.0):
    """Track the person with look_at_person and nod once when they are straight ahead."""
    nodded = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, duration=0.1)
        if not nodded and abs(p.bearing) < 0.2:
            tilt_head(angle=depth, duration=0.2)
            look_at_person(person=p, duration=0.2)
            nodded = True
        wait(seconds=0.05)
