"""Oracle animator: Excuse me (mobile robot, corridor_block).

The robot drives towards the person blocking the corridor, stops at a polite distance, makes eye
contact, lights up and says "Excuse me", waits for the person to step aside, then passes on the
other side with a comfortable gap, thanks them and carries on down the corridor. Waypoints are in
the world frame: the robot starts at the origin, so the line from there to the person is the way on.
"""


def unit_towards(x: float = 1.0, y: float = 0.0):
    """The unit vector from the origin (where the robot starts) to the point (x, y)."""
    norm = max(0.001, math.hypot(x, y))
    return [x / norm, y / norm]


def wait_for_way_clear(x: float = 0.0, y: float = 0.0, clear_distance: float = 0.5, timeout: float = 10.0):
    """Wait until the person has moved at least `clear_distance` from (x, y) and stopped; return them (or None)."""
    p = nearest_person()
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None:
            return None
        look_at_person(p, speed=1.5)
        if math.hypot(p.x - x, p.y - y) >= clear_distance and not p.walking:
            return p
        wait(seconds=0.2)
    return p


def excuse(stop_distance: float = 1.2, drive_speed: float = 0.5, pass_offset: float = 0.3,
           pass_clearance: float = 1.0, go_past: float = 2.0, wait_timeout: float = 10.0,
           phrase: str = "Excuse me, may I get through?", thanks: str = "Thank you!"):
    """Say excuse me to a person blocking the way, wait for them to step aside, then pass them politely."""
    p = nearest_person()
    if p is None:
        move_forward(distance=go_past, speed=drive_speed)
        return
    u = unit_towards(x=p.x, y=p.y)
    px = p.x
    py = p.y
    # approach and stop at a polite distance
    face_person(p, speed=0.8)
    if p.distance > stop_distance:
        move_forward(distance=p.distance - stop_distance, speed=drive_speed)
    p = nearest_person()
    if p is None:
        move_forward(distance=go_past, speed=drive_speed)
        return
    look_at_person(p, speed=1.5)
    set_light(color="yellow", pattern="pulse", brightness=0.8)
    say(text=phrase)
    moved = wait_for_way_clear(x=px, y=py, clear_distance=0.5, timeout=wait_timeout)
    if moved is None:
        moved = p
    # pass on the side away from where the person stepped
    lateral = -u[1] * (moved.x - px) + u[0] * (moved.y - py)
    side = 1.0
    if lateral > 0:
        side = -1.0
    nx = -u[1] * side * pass_offset
    ny = u[0] * side * pass_offset
    # thank them as the way clears, then look ahead and go by with a comfortable gap
    look_at_person(moved, speed=1.5)
    set_light(color="green", pattern="solid", brightness=0.6)
    say(text=thanks, wait=False)
    look_forward(speed=1.5)
    navigate_to(x=px - u[0] * pass_clearance * 0.5 + nx, y=py - u[1] * pass_clearance * 0.5 + ny,
                speed=drive_speed)
    navigate_to(x=px + u[0] * pass_clearance + nx, y=py + u[1] * pass_clearance + ny, speed=drive_speed)
    navigate_to(x=px + u[0] * go_past, y=py + u[1] * go_past, speed=drive_speed)
    lights_off()
