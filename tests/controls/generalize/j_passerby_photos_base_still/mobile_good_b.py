def j_passerby_photos_base_still():
    """A pink pulse and a nod for the camera, the head panned to their bearing."""
    p = wait_for_person(max_distance=2.9, timeout=10.0)
    if p is None:
        return
    set_light(color="pink", pattern="pulse", duration=3.0)
    pan_head(angle=p.bearing, speed=2.0)
    tilt_head(angle=0.3, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    for i in range(20):
        p = nearest_person()
        if p is None:
            break
        pan_head(angle=p.bearing, speed=2.0)
        wait(seconds=0.1)
