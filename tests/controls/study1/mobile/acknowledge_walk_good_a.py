"""Control (correct): the robot turns its whole base to keep facing the passer-by (head straight), and
gives one deep nod when they are closest; no words."""


def acknowledge_walk(turn_speed: float = 1.2, nod_depth: float = 0.3, nod_within: float = 2.8,
                     watch_time: float = 12.0):
    """Face the passing person with the base, nod once when they come within `nod_within` m, then look ahead."""
    p = wait_for_person(max_distance=6.0, timeout=5.0)
    nodded = False
    for i in range(int(watch_time / 0.1)):
        p = nearest_person()
        if p is None or (nodded and p.distance > 4.2):
            break
        face_person(p, speed=turn_speed)
        if not nodded and p.distance <= nod_within:
            tilt_head(angle=nod_depth, speed=2.0)
            tilt_head(angle=0.0, speed=2.0)
            nodded = True
        wait(seconds=0.1)
