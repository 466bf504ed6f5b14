def get_past(beyond_m: float = 1.5, clearance_m: float = 0.5, timeout: float = 40.0, speed: float = 0.4):
    """Get past: go by someone in the way ahead once they have moved aside (never pushes past), and carry on beyond.

    beyond_m: 0.5..3.0 m
    clearance_m: 0.3..1.0 m
    timeout: 0.0..55.0 s
    speed: 0.1..0.8 m/s
    """
    p = nearest_person()
    if p is None:
        move_forward(distance=beyond_m, speed=speed)
        return
    for i in range(int(timeout / 0.25)):
        p = nearest_person()
        if p is None:
            break
        side = p.distance * math.sin(p.bearing)
        if abs(side) >= clearance_m and not p.walking:
            break
        wait(seconds=0.25)
    if p is not None and abs(p.distance * math.sin(p.bearing)) < clearance_m:
        return  # still in the way: do not push past
    ahead = 0.0 if p is None else max(0.0, p.distance * math.cos(p.bearing))
    move_forward(distance=min(ahead + beyond_m, 5.0), speed=speed)
