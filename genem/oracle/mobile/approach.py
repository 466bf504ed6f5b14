"""Oracle animator: Approach a person who says "Come here." (mobile robot, come_here). No speech.

The robot listens; when asked, it looks at the person and nods to show it understood, then drives
over, stops at a polite distance facing them, and looks up at them, ready.
"""


def acknowledging_nod(person=None, depth: float = 0.2, speed: float = 1.2):
    """Nod once while looking at the person: dip `depth` below eye contact and come back."""
    if person is None:
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
        return
    face_tilt = -math.atan2(0.4, max(0.3, person.distance))  # faces are about 0.4 m above the head
    tilt_head(angle=face_tilt + depth, speed=speed)
    look_at_person(person, speed=speed)


def approach(polite_distance: float = 1.0, speed: float = 0.5, nod_depth: float = 0.25,
             listen_timeout: float = 8.0, approach_timeout: float = 15.0):
    """When asked to come, nod, drive to the person and stop at `polite_distance` facing them."""
    heard = listen(timeout=listen_timeout)
    p = nearest_person()
    if p is None:
        return
    if heard == "":
        look_at_person(p, speed=1.5)  # nobody called: notice the person, but do not walk up uninvited
        return
    look_at_person(p, speed=1.5)
    acknowledging_nod(p, depth=nod_depth, speed=1.5)
    set_light(color="blue", pattern="solid", brightness=0.6)
    look_forward(speed=1.5)
    navigate_to_person(p, distance=polite_distance, speed=speed, timeout=approach_timeout)
    p = nearest_person()
    if p is not None:
        face_person(p, speed=0.8)
        look_at_person(p, speed=1.5)
    set_light(color="blue", pattern="solid", brightness=0.6, duration=1.0)
