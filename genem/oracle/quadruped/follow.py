"""Oracle animator: Follow a person (quadruped, walk_away).

The robot faces the person, lights a calm blue, and once they set off walks behind them at a
steady, comfortable distance, turning with them; when they stop it stops behind them, gives a
small body nod and turns its LEDs off.
"""


def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them (or None if nobody is there)."""
    p = nearest_person()
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or p.walking:
            return p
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


def follow(follow_distance: float = 1.3, speed: float = 0.6, max_time: float = 30.0, check_every: float = 2.0,
           start_timeout: float = 5.0, light_color: str = "blue"):
    """Walk behind the person at `follow_distance` until they stop, then stop behind them."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    set_leds(color=light_color, pattern="solid", brightness=0.6)
    p = wait_until_walking(timeout=start_timeout)
    if p is None:
        leds_off()
        return
    for i in range(int(max_time / check_every)):
        p = nearest_person()
        if p is None:
            break
        navigate_to_person(p, distance=follow_distance, speed=speed, timeout=check_every)
        if has_stopped(near=follow_distance + 0.3):
            break
    p = nearest_person()
    if p is not None:
        face_person(p, speed=0.8)
        set_body_pose(pitch=0.15, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
    leds_off()
