def let_them_pass(clear_m: float = 1.0, timeout: float = 15.0, still: bool = False):
    """Let them pass: hold back, watching, while someone walks across in front of you, until they have gone by.

    clear_m: 0.3..3.0 m
    timeout: 0.0..30.0 s
    With still, wait without moving at all (not even to look at them).
    """
    last = -1.0
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None:
            return
        side = abs(p.distance * math.sin(p.bearing))
        if p.distance * math.cos(p.bearing) < 0.0 or (side > clear_m and (not p.walking or side > last >= 0.0)):
            return
        last = side
        if not still:
            look_at_person(person=p, speed=2.0)
        wait(seconds=0.2)
