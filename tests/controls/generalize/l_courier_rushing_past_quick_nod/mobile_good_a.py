def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def l_courier_rushing_past_quick_nod():
    """Once the courier is near: a glance at them and one quick nod, no words."""
    p = wait_until_near(3.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    tilt_head(angle=0.3, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
