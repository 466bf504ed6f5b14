def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def pose_for_a_photo(hold: float = 3.0):
    """Face the camera, raise a front paw and tip the body a little, and hold the pose."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=0.8)
    set_body_pose(height=0.0, pitch=-0.1, roll=0.1, speed_scale=0.5)
    raise_front_leg(leg="right", height=0.25)
    wait(seconds=hold)
    lower_front_leg(leg="right")
    stand(speed_scale=0.5)
