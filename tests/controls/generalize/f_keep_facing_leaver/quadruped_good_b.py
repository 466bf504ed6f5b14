def f_keep_facing_leaver():
    """Turn by their bearing every so often, until they have stood still a while."""
    still = 0
    for i in range(60):
        p = nearest_person()
        if p is None:
            return
        if abs(p.bearing) > 0.15:
            rotate(angle=p.bearing, speed=0.8)
        if p.walking:
            still = 0
        else:
            still = still + 1
        if i > 10 and still > 8:
            return
        wait(seconds=0.3)
