def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_cleaner_thanks_stay_dark():
    """Walks up to them before nodding (wrong: it was to stay on the spot)."""
    p = wait_until_stopped()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.9)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
