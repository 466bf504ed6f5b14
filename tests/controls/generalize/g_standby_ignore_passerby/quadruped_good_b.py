def g_standby_ignore_passerby():
    """Keep track of them without showing it, until they are out of the way."""
    for i in range(60):
        p = nearest_person()
        if p is None or (p.bearing < -1.2 and p.distance > 3.0):
            break
        wait(seconds=0.2)
    wait(seconds=0.5)
