"""Oracle animator: Teaching session (quadruped, teach). It cannot speak.

The robot turns to keep the person in view as they walk up, faces them and steps a little closer
to a comfortable distance, and attends to the lesson with its nose slightly raised and a small body
nod a moment into each line. When asked "Did you get that?" it waits for the question to finish,
nods clearly, shows green LEDs and plays a happy sound: understood.
"""


def body_nod(pitch: float = 0.2, rest_pitch: float = -0.08, speed_scale: float = 0.5):
    """A body nod from the attentive nose-up pose and back to it."""
    set_body_pose(pitch=pitch, speed_scale=speed_scale)
    set_body_pose(pitch=rest_pitch, speed_scale=speed_scale)


def watch_arrival(timeout: float = 10.0, arrive_distance: float = 2.5):
    """Turn to face the person as they walk up, until they stop within `arrive_distance`; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            if abs(p.bearing) > 0.05:
                face_person(p, speed=1.0)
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


def teach(comfortable_distance: float = 1.2, nod_pitch: float = 0.15, nod_delay: float = 1.0,
          arrive_timeout: float = 10.0, lesson_timeout: float = 25.0):
    """Face the person who comes to teach, nod along to each line, and show understanding when asked."""
    p = watch_arrival(timeout=arrive_timeout, arrive_distance=2.5)
    if p is None:
        return
    face_person(p, speed=0.8)
    if p.distance > comfortable_distance + 0.2:
        navigate_to_person(p, distance=comfortable_distance, speed=0.4, timeout=4.0)
    set_body_pose(pitch=-0.08, speed_scale=0.4)
    set_leds(color="blue", pattern="solid", brightness=0.4)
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
                wait_until_quiet(timeout=5.0)
                body_nod(pitch=nod_pitch + 0.1, rest_pitch=0.0, speed_scale=0.6)
                set_leds(color="green", pattern="solid", brightness=1.0, duration=3.0)
                play_sound(sound="happy")
                return
            pending = True
            since_line = 0.0
        if pending and since_line >= nod_delay:
            body_nod(pitch=nod_pitch, rest_pitch=-0.08, speed_scale=0.5)
            pending = False
        if abs(p.bearing) > 0.1:
            face_person(p, speed=0.8)
        wait(seconds=step)
        since_line = since_line + step
    leds_off()
