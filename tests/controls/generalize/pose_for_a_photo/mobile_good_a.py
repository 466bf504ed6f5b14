def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def pose_for_a_photo(hold: float = 4.0, tilt: float = 0.15):
    """When they stand still, face them, look into the camera with a slight head tilt and a warm light, hold."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    look_at_person(person=p, speed=1.5)
    pan_head(angle=tilt, speed=1.0)
    set_light(color="pink", pattern="solid", brightness=0.7)
    wait(seconds=hold)
    lights_off()
    look_forward(speed=1.0)
