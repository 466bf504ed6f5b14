def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def l_courier_rushing_past_quick_nod():
    """Turns on the spot to face them, then nods once."""
    p = wait_until_near(3.5)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    set_body_pose(pitch=0.25)
    stand()
