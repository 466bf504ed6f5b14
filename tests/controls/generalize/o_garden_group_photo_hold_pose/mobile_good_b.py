def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_garden_group_photo_hold_pose():
    """A jaunty head turn to the left, held for two and a half seconds, no light."""
    p = wait_until_stopped()
    if p is None:
        return
    pan_head(angle=0.3, speed=1.0)
    tilt_head(angle=-0.1, speed=1.0)
    wait(seconds=2.5)
    look_forward(speed=1.0)
