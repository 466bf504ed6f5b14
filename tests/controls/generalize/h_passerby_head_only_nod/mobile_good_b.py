def h_passerby_head_only_nod():
    """Pan the head along with them from their bearing; a slower nod as they cross ahead."""
    nodded = False
    for i in range(110):
        p = nearest_person()
        if p is None:
            break
        pan_head(angle=p.bearing, speed=3.0)
        if not nodded and abs(p.y) < 1.0:
            tilt_head(angle=0.4, speed=2.0)
            tilt_head(angle=0.0, speed=2.0)
            nodded = True
        wait(seconds=0.1)
    look_forward()
