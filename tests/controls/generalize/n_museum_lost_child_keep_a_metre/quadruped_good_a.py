def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_museum_lost_child_keep_a_metre():
    """Once he stops: faces him, a calm green pulse and a small body nod."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p, speed=0.5)
    set_leds(color="green", pattern="pulse", brightness=0.5)
    set_body_pose(pitch=0.2, speed_scale=0.4)
    set_body_pose(speed_scale=0.4)
    wait(seconds=2.0)
