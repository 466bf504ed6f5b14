"""Oracle animator: Pay attention to a person talking (Reachy Mini, talking).

Active listening on a desk robot: it turns its body to the speaker, keeps its eyes on their face with the head
tilted a little, pricks its antennas forward like ears, and gives a small nod a moment after each thing they say
(and once more when they finish), never speaking over them.
"""


def small_nod(person=None, depth: float = 0.18, seconds: float = 0.25):
    """A small nod below eye contact and back to the face."""
    face = -math.atan2(0.6, max(0.3, person.distance))
    tilt_head(angle=face + depth, duration=seconds)
    look_at_person(person=person, duration=seconds)


def attention(nod_depth: float = 0.18, nod_delay: float = 1.4, quiet_timeout: float = 3.5, ears: float = 0.35,
              head_tilt: float = 0.12):
    """Listen actively: face the speaker with a slight head tilt and the antennas pricked forward, nod a moment
    into each of their lines and once more when they finish, without interrupting."""
    p = nearest_person()
    if p is None:
        return
    turn_body(angle=max(-2.79, min(2.79, p.bearing)), duration=0.9)
    look_at_person(person=p, duration=0.4)
    roll_head(angle=head_tilt, duration=0.5)
    set_antennas(left=-ears, right=-ears, duration=0.4)
    for i in range(8):
        line = listen(timeout=quiet_timeout)
        if line == "":
            break
        wait(seconds=nod_delay)
        small_nod(person=p, depth=nod_depth, seconds=0.25)
    small_nod(person=p, depth=nod_depth, seconds=0.3)
    set_antennas(duration=0.5)
