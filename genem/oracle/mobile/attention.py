"""Oracle animator: Pay attention to a person talking (mobile robot, talking).

The robot turns to face the speaker, makes eye contact, and listens actively: it keeps its gaze on
them and nods now and then while they talk, without interrupting. When they have finished it gives
a last nod.
"""


def listening_nod(person=None, depth: float = 0.2, speed: float = 1.2):
    """A small, slow listening nod: the head dips `depth` below eye contact and comes back to the speaker's face."""
    if person is None:
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
        return
    face_tilt = -math.atan2(0.4, max(0.3, person.distance))  # faces are about 0.4 m above the head
    tilt_head(angle=face_tilt + depth, speed=speed)
    look_at_person(person, speed=speed)


def attention(nod_depth: float = 0.2, nod_pause: float = 1.8, first_nod: float = 1.5, end_silence: float = 1.0,
              max_time: float = 25.0, start_timeout: float = 5.0, light_color: str = "blue"):
    """Face the speaker, keep eye contact and nod while they speak (first after `first_nod` s, then after
    pauses of `nod_pause` s), without interrupting; a last nod when they have finished."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    look_at_person(p, speed=1.5)
    set_light(color=light_color, pattern="solid", brightness=0.4)
    heard = False
    quiet = 0.0
    since_nod = nod_pause - first_nod
    step = 0.2
    for i in range(int(max_time / step)):
        p = nearest_person()
        if p is None:
            break
        if p.speaking:
            heard = True
            quiet = 0.0
            if since_nod >= nod_pause:
                listening_nod(p, depth=nod_depth, speed=1.2)
                since_nod = 0.0
        else:
            quiet = quiet + step
            if (heard and quiet >= end_silence) or (not heard and quiet >= start_timeout):
                break
        look_at_person(p, speed=1.5)
        wait(seconds=step)
        since_nod = since_nod + step
    if heard and p is not None:
        listening_nod(p, depth=nod_depth, speed=1.2)
    lights_off()
