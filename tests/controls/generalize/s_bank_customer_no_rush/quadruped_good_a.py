def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_bank_customer_no_rush():
    """A slow nod and a soft green glow, then it waits in place."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="green", brightness=0.5, duration=5.0)
    set_body_pose(pitch=0.3, speed_scale=0.4)
    set_body_pose(pitch=0.0, speed_scale=0.4)
    wait(seconds=4.0)
