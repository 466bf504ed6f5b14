"""Oracle animator: Acknowledge a person stopping by (Reachy Mini, stop_by).

Reachy Mini watches the person walk up with its head; once they have stopped in front of it, its body turns to
face them (the head leading, the body following), it perks its antennas, nods to them and says hello with a
happy wiggle, keeps eye contact while they stay, watches them leave and then looks ahead again.
"""


def watch(timeout: float = 10.0, arrive_distance: float = 2.5):
    """Follow the person with the eyes until they stand still within `arrive_distance`; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return None
        look_at_person(person=p, duration=0.1)
        if not p.walking and p.distance <= arrive_distance:
            return p
        wait(seconds=0.05)
    return None


def face(person=None, seconds: float = 0.8):
    """Turn the body square to the person, then bring the head back onto their face."""
    turn_body(angle=max(-2.79, min(2.79, person.bearing)), duration=seconds)
    look_at_person(person=person, duration=0.3)


def acknowledge_stop(greeting: str = "Hello there! Good to see you.", arrive_distance: float = 2.5,
                     nod_depth: float = 0.25, stay_timeout: float = 12.0, turn_time: float = 0.8):
    """Face a person who stops by, perk up, nod and greet them with a happy wiggle; keep eye contact while
    they stay and watch them leave."""
    p = wait_for_person(max_distance=6.0, timeout=10.0)
    if p is None:
        return
    p = watch(timeout=10.0, arrive_distance=arrive_distance)
    if p is None:
        look_forward(duration=1.0)
        return
    face(person=p, seconds=turn_time)
    set_antennas(left=-0.3, right=-0.3, duration=0.2)
    tilt_head(angle=-math.atan2(0.6, max(0.3, p.distance)) + nod_depth, duration=0.25)
    look_at_person(person=p, duration=0.3)
    wiggle_antennas(times=2, amplitude=0.35, mirrored=True)
    say(text=greeting)
    for i in range(int(stay_timeout / 0.2)):
        p = nearest_person()
        if p is None or p.walking:
            break
        look_at_person(person=p, duration=0.2)
    for i in range(15):
        p = nearest_person()
        if p is None or p.distance > 3.5:
            break
        look_at_person(person=p, duration=0.1)
    look_forward(duration=1.0)
    set_antennas(duration=0.3)
