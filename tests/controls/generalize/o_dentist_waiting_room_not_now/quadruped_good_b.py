def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_dentist_waiting_room_not_now():
    """A slow nod, then turns to face well off to the left and settles there."""
    p = wait_until_stopped()
    if p is None:
        return
    set_body_pose(pitch=0.25, speed_scale=0.4)
    set_body_pose(pitch=0.0, speed_scale=0.4)
    face_heading(heading=1.9, speed=0.8)
    wait(seconds=3.0)
