"""Oracle animator: Follow a person (mobile robot, walk_away).

The robot looks at the person, lights a calm blue to show it is with them, and once they set off
follows behind at a steady, comfortable distance, turning with them; when they stop it stops
behind them, nods and turns the light off.
"""


def wait_until_walking(timeout: float = 5.0):
    """Keep eye contact until the person starts to walk; return them (or None if nobody is there)."""
    p = nearest_person()
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or p.walking:
            return p
        look_at_person(p, speed=1.5)
        wait(seconds=0.1)
    return p


def has_stopped(near: float = 1.5, settle: float = 0.3):
    """Whether the person is standing still within `near` metres (checked twice, `settle` seconds apart)."""
    p = nearest_person()
    if p is None or p.walking or p.distance > near:
        return False
    wait(seconds=settle)
    p = nearest_person()
    return p is not None and not p.walking


def follow(follow_distance: float = 1.2, speed: float = 0.6, max_time: float = 30.0, check_every: float = 2.0,
           start_timeout: float = 5.0, light_color: str = "blue"):
    """Follow the person from behind at `follow_distance` until they stop, then stop behind them."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    set_light(color=light_color, pattern="solid", brightness=0.6)
    p = wait_until_walking(timeout=start_timeout)
    if p is None:
        lights_off()
        return
    look_forward(speed=1.5)
    for i in range(int(max_time / check_every)):
        p = nearest_person()
        if p is None:
            break
        navigate_to_person(p, distance=follow_distance, speed=speed, timeout=check_every)
        if has_stopped(near=follow_distance + 0.3):
            break
        p = nearest_person()
    p = nearest_person()
    if p is not None:
        look_at_person(p, speed=1.5)
        tilt_head(angle=-math.atan2(0.4, max(0.3, p.distance)) + 0.15, speed=1.2)  # a small "here I am" nod
        look_at_person(p, speed=1.2)
    lights_off()
