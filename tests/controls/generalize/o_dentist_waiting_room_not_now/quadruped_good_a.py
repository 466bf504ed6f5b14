def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_dentist_waiting_room_not_now():
    """A small body nod, then a half turn away, waiting quietly."""
    p = wait_until_stopped()
    if p is None:
        return
    set_body_pose(pitch=0.2)
    set_body_pose(pitch=0.0)
    rotate(angle=3.1416)
    wait(seconds=2.0)
