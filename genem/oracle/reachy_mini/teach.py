"""Oracle animator: Be taught a short lesson (Reachy Mini, teach).

Reachy Mini cannot come closer, so it watches the teacher arrive and turns its body square to them, pricks its
antennas and keeps eye contact; it nods a moment into each line of the lesson, and when asked "Did you get that?"
it lets them finish, nods, wiggles its antennas with a happy chime and says "Yes, I understand.".
"""


def newest_line(previous: str = "", timeout: float = 8.0):
    """The teacher's newest line if it is not `previous`, else the next thing they say ('' if none comes)."""
    p = nearest_person()
    if p is not None and p.last_said != previous:
        return p.last_said
    return listen(timeout=timeout)


def nod_to(person=None, depth: float = 0.22):
    """A nod towards the person's face and back to eye contact."""
    tilt_head(angle=-math.atan2(0.6, max(0.3, person.distance)) + depth, duration=0.25)
    look_at_person(person=person, duration=0.25)


def teach(nod_depth: float = 0.22, nod_delay: float = 1.0, ears: float = 0.3, reply: str = "Yes, I understand.",
          arrive_timeout: float = 10.0):
    """Be a good student: face the arriving teacher with pricked antennas, nod a moment into each line, and when
    asked, let them finish, nod, wiggle the antennas with a chime and answer."""
    p = wait_for_person(max_distance=5.0, timeout=arrive_timeout)
    for i in range(int(arrive_timeout / 0.1)):
        p = nearest_person()
        if p is None or not p.walking:
            break
        look_at_person(person=p, duration=0.1)
    if p is None:
        return
    turn_body(angle=max(-2.79, min(2.79, p.bearing)), duration=0.8)
    look_at_person(person=p, duration=0.3)
    set_antennas(left=-ears, right=-ears, duration=0.3)
    line = ""
    while "?" not in line:
        line = newest_line(previous=line, timeout=8.0)
        if line == "":
            return
        wait(seconds=nod_delay)
        nod_to(person=p, depth=nod_depth)
    for i in range(30):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.2)
    nod_to(person=p, depth=nod_depth)
    play_sound(sound="chime")
    wiggle_antennas(times=2, amplitude=0.4, mirrored=True)
    say(text=reply)
