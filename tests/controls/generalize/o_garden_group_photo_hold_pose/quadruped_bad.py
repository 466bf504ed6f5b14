def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_garden_group_photo_hold_pose():
    """Raises a paw but puts it down again after a second (wrong: at least two)."""
    p = wait_until_stopped()
    if p is None:
        return
    raise_front_leg(leg="right", height=0.25)
    wait(seconds=1.0)
    lower_front_leg(leg="right")
