"""Oracle animator: Acknowledge a person walking by (mobile robot, walk_by). No speech.

The robot notices the person, follows them with its head (eye contact) as they cross in front
of it, gives a small nod when they are roughly in front of it, keeps watching them go, and then
looks ahead again. The base stays put: this is an acknowledgement, not an invitation.
"""


def nod_at(person=None, depth: float = 0.2, speed: float = 1.2):
    """A quick acknowledging nod: dip `depth` below eye contact and come back to the person's face."""
    if person is None:
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
        return
    face_tilt = -math.atan2(0.4, max(0.3, person.distance))  # faces are about 0.4 m above the head
    tilt_head(angle=face_tilt + depth, speed=speed)
    look_at_person(person, speed=speed)


def acknowledge_walk(notice_distance: float = 6.0, track_speed: float = 2.5, nod_depth: float = 0.25,
                     nod_speed: float = 2.0, nod_bearing: float = 0.35, leave_distance: float = 4.2,
                     watch_time: float = 15.0):
    """Track a passing person with the head, nod once as they pass in front, then look ahead again."""
    p = wait_for_person(max_distance=notice_distance, timeout=5.0)
    if p is None:
        return
    nodded = False
    step = 0.1
    for i in range(int(watch_time / step)):
        p = nearest_person()
        if p is None:
            break
        if nodded and (p.distance > leave_distance or not p.walking):
            break
        look_at_person(p, speed=track_speed)
        if not nodded and abs(p.bearing) < nod_bearing:
            nod_at(p, depth=nod_depth, speed=nod_speed)
            nodded = True
        wait(seconds=step)
    wait(seconds=0.3)
    look_forward(speed=1.0)
