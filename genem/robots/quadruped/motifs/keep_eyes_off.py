def keep_eyes_off(degrees: float = 60.0, timeout: float = 20.0):
    """Keep your eyes off someone: turn away from them until they have gone by or finished talking (privacy, discretion).

    degrees: 30..90 deg
    timeout: 1.0..60.0 s
    """
    p = nearest_person()
    sign = 1.0 if p is None or p.bearing > 0.0 else -1.0  # the side they start on; the body turns to the other
    rotate(angle=-sign * math.radians(degrees), speed=1.2)
    spoke = False
    quiet = 0.0
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or p.distance > 5.0 or (spoke and quiet >= 1.5) or (
                p.walking and -sign * p.distance * math.sin(p.bearing - sign * math.radians(degrees)) > 1.0):
            break  # gone by (well over to the other side), or finished talking
        spoke = spoke or p.speaking
        quiet = 0.0 if p.speaking else quiet + 0.2
        wait(seconds=0.2)
    rotate(angle=sign * math.radians(degrees), speed=1.2)
