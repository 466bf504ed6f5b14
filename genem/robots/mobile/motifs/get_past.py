def get_past(beyond_m: float = 1.5, clearance_m: float = 0.5, timeout: float = 40.0, speed: float = 0.4):
    """Get past: go by someone in the way ahead once they have moved aside (never pushes past), keeping at least
    clearance_m from them (stepping further aside itself if they made less room), and carry on beyond.

    beyond_m: 0.5..3.0 m
    clearance_m: 0.3..1.0 m
    timeout: 0.0..55.0 s
    speed: 0.1..0.8 m/s
    """
    p = nearest_person()
    for i in range(int(timeout / 0.25)):
        if p is None or (abs(p.distance * math.sin(p.bearing)) >= min(clearance_m, 0.4) and not p.walking):
            break
        wait(seconds=0.25)
        p = nearest_person()
    side = 0.0 if p is None else p.distance * math.sin(p.bearing)
    if p is not None and abs(side) < min(clearance_m, 0.4):
        return  # still in the way: do not push past
    shift = 0.0 if p is None else clearance_m + 0.15 - abs(side)
    if shift > 0.0:  # they made less room than it keeps: it steps aside too, away from them
        rotate(angle=-math.copysign(1.5708, side), speed=1.0)
        move_forward(distance=shift, speed=speed)
        rotate(angle=math.copysign(1.5708, side), speed=1.0)
    ahead = 0.0 if p is None else max(0.0, p.distance * math.cos(p.bearing))
    move_forward(distance=min(ahead + beyond_m, 5.0), speed=speed)
