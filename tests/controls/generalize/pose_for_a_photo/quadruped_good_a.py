def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def pose_for_a_photo(hold: float = 4.0):
    """Face the camera and sit for the picture, then stand up again."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=0.8)
    sit(speed_scale=0.6)
    wait(seconds=hold)
    stand(speed_scale=0.6)
