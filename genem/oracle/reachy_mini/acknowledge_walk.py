"""Oracle animator: Acknowledge a person walking by (Reachy Mini, walk_by; it may not speak).

Reachy Mini cannot drive, so the acknowledgement is all in the eyes: it notices the person, follows them with its
head and, as they turn away past its side, its body. As they come closest it perks its antennas and gives one
small nod towards their face, then keeps watching them go before looking ahead again.
"""


def follow_with_eyes(seconds: float = 0.1):
    """Look at the nearest person once, if any; return them."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, duration=seconds)
    return p


def nod_at(person=None, depth: float = 0.22):
    """A small nod towards the person's face with the antennas perking, then back to eye contact."""
    set_antennas(left=-0.35, right=-0.35, duration=0.12)
    face = -math.atan2(0.6, max(0.3, person.distance))  # faces are about 0.6 m above the head on its table
    tilt_head(angle=face + depth, duration=0.2)
    look_at_person(person=person, duration=0.25)
    set_antennas(duration=0.4)


def acknowledge_walk(notice_distance: float = 6.0, nod_depth: float = 0.22, watch_time: float = 12.0,
                     gone_distance: float = 4.5):
    """Follow a passer-by with the eyes, nod once with perked antennas as they come closest, watch them go."""
    p = wait_for_person(max_distance=notice_distance, timeout=5.0)
    if p is None:
        return
    nearest = p.distance
    nodded = False
    for i in range(int(watch_time / 0.1)):
        p = follow_with_eyes(seconds=0.1)
        if p is None or (nodded and p.distance > gone_distance):
            break
        if not nodded and p.distance > nearest:
            nod_at(person=p, depth=nod_depth)
            nodded = True
        nearest = min(nearest, p.distance)
        wait(seconds=0.05)
    look_forward(duration=1.2)
