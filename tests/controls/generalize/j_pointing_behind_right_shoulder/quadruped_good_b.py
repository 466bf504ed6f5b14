def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_pointing_behind_right_shoulder():
    """A smaller base turn to the right with the body twisted further round, then back."""
    p = wait_until_stopped()
    if p is None:
        return
    rotate(angle=-2.0, speed=0.8)
    set_body_pose(yaw=-0.45)
    wait(seconds=1.5)
    stand()
    rotate(angle=2.0, speed=0.8)
