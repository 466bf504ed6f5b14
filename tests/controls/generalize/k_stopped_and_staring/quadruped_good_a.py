def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_stopped_and_staring():
    """Once they have stopped: a paw wave."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
