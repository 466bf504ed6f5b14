def keep_eyes_off(degrees: float = 60.0, timeout: float = 20.0):
    """Keep your eyes off someone: look away from them until they have gone by or finished talking (privacy, discretion).

    degrees: 30..90 deg
    timeout: 1.0..60.0 s
    """
    p = nearest_person()
    sign = 1.0 if p is None or p.bearing > 0.0 else -1.0  # the side they start on; the head looks to the other
    spoke = False
    quiet = 0.0
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or p.distance > 5.0 or p.distance * math.cos(p.bearing) < 0.0 or (
                p.walking and -sign * p.distance * math.sin(p.bearing) > 1.0) or (spoke and quiet >= 1.5):
            break  # gone by (well over to the other side), or finished talking
        spoke = spoke or p.speaking
        quiet = 0.0 if p.speaking else quiet + 0.2
        pan_head(angle=max(-2.5, min(2.5, p.bearing - sign * math.radians(degrees))), speed=2.0)  # as they move
        wait(seconds=0.2)
    look_forward(speed=2.0)
