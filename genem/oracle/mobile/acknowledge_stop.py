"""Oracle animator: Acknowledge a person stopping by (mobile robot, stop_by).

The robot watches the person walk up; once they have stopped in front of it, it turns to face
them, makes eye contact, nods, lights up warmly and says hello, keeps eye contact while they
stay, watches them leave and then looks ahead again.
"""


def watch(timeout: float = 8.0, speed: float = 2.0, arrive_distance: float = 2.5):
    """Follow the person with the head until they stand still within `arrive_distance`; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return None
        look_at_person(p, speed=speed)
        if not p.walking and p.distance <= arrive_distance:
            return p
        wait(seconds=0.1)
    return None


def greeting_nod(person=None, depth: float = 0.2, speed: float = 1.2):
    """Nod once towards the person: dip `depth` below eye contact and come back."""
    if person is None:
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
        return
    face_tilt = -math.atan2(0.4, max(0.3, person.distance))  # faces are about 0.4 m above the head
    tilt_head(angle=face_tilt + depth, speed=speed)
    look_at_person(person, speed=speed)


def acknowledge_stop(greeting: str = "Hello there!", notice_distance: float = 6.0, arrive_distance: float = 2.5,
                     nod_depth: float = 0.25, stay_timeout: float = 12.0, light_color: str = "cyan"):
    """Face a person who stops by, make eye contact, nod and greet them; watch them leave."""
    p = wait_for_person(max_distance=notice_distance, timeout=10.0)
    if p is None:
        return
    p = watch(timeout=10.0, speed=2.0, arrive_distance=arrive_distance)
    if p is None:
        look_forward(speed=1.0)
        return
    face_person(p, speed=1.0)
    look_at_person(p, speed=1.5)
    greeting_nod(p, depth=nod_depth, speed=1.5)
    set_light(color=light_color, pattern="solid", brightness=0.8)
    say(text=greeting)
    # keep eye contact while they stay
    for i in range(int(stay_timeout / 0.2)):
        p = nearest_person()
        if p is None or p.walking:
            break
        look_at_person(p, speed=1.5)
        wait(seconds=0.2)
    # watch them go for a moment
    for i in range(15):
        p = nearest_person()
        if p is None or p.distance > 3.5:
            break
        look_at_person(p, speed=2.0)
        wait(seconds=0.1)
    lights_off()
    look_forward(speed=1.0)
