def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_nurse_good_news_ward_asleep():
    """A happy wiggle of the body from side to side, no lights, no sound."""
    p = wait_until_stopped()
    if p is None:
        return
    for i in range(2):
        set_body_pose(roll=0.2, yaw=0.15, speed_scale=1.0)
        set_body_pose(roll=-0.2, yaw=-0.15, speed_scale=1.0)
    stand()
