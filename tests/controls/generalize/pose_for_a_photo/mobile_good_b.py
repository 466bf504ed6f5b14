def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def pose_for_a_photo(hold: float = 3.0):
    """Look into the camera, say cheese, then freeze in place for the shot."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    say(text="Cheese!")
    wait(seconds=hold)
