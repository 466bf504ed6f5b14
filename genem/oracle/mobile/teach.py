"""Oracle animator: Teaching session (mobile robot, teach).

The robot watches the person walk up, turns to face them and moves a little closer to a
comfortable distance, and attends to the lesson: eye contact throughout and a nod a moment into
each line. When asked "Did you get that?" it waits for the question to finish, nods, shows green
and answers "Yes, I understand."
"""


def attentive_nod(person=None, depth: float = 0.2, speed: float = 1.2):
    """A small nod: the head dips `depth` below eye contact and comes back to the person's face."""
    if person is None:
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
        return
    face_tilt = -math.atan2(0.4, max(0.3, person.distance))  # faces are about 0.4 m above the head
    tilt_head(angle=face_tilt + depth, speed=speed)
    look_at_person(person, speed=speed)


def watch_arrival(timeout: float = 10.0, arrive_distance: float = 2.5):
    """Follow the person with the head until they stop within `arrive_distance`; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            look_at_person(p, speed=2.0)
            if not p.walking and p.distance <= arrive_distance:
                return p
        wait(seconds=0.1)
    return None


def wait_until_quiet(timeout: float = 5.0):
    """Wait until the person has finished speaking; return them (or None)."""
    p = nearest_person()
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or not p.speaking:
            return p
        wait(seconds=0.1)
    return p


def teach(comfortable_distance: float = 1.2, nod_depth: float = 0.2, nod_delay: float = 1.0,
          arrive_timeout: float = 10.0, lesson_timeout: float = 25.0, reply: str = "Yes, I understand."):
    """Face the person who comes to teach, nod along to each line, and confirm understanding when asked."""
    p = watch_arrival(timeout=arrive_timeout, arrive_distance=2.5)
    if p is None:
        look_forward(speed=1.0)
        return
    face_person(p, speed=0.8)
    if p.distance > comfortable_distance + 0.2:
        navigate_to_person(p, distance=comfortable_distance, speed=0.4, timeout=4.0)
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    set_light(color="blue", pattern="solid", brightness=0.4)
    last = ""
    pending = False
    since_line = 0.0
    step = 0.2
    for i in range(int(lesson_timeout / step)):
        p = nearest_person()
        if p is None:
            break
        if p.last_said != last:
            last = p.last_said
            if "?" in last:
                p = wait_until_quiet(timeout=5.0)
                if p is not None:
                    look_at_person(p, speed=1.5)
                attentive_nod(p, depth=nod_depth + 0.05, speed=1.2)
                set_light(color="green", pattern="solid", brightness=1.0, duration=3.0)
                say(text=reply)
                return
            pending = True
            since_line = 0.0
        if pending and since_line >= nod_delay:
            attentive_nod(p, depth=nod_depth, speed=1.2)
            pending = False
        look_at_person(p, speed=1.5)
        wait(seconds=step)
        since_line = since_line + step
    lights_off()
