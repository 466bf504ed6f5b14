def wait_until_stopped(distance: float = 2.5, timeout: float = 10.0):
    """Return the person once they have come within distance and stopped walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def l_pet_shop_sit_for_a_treat():
    """Faces the customer, sits slowly, and stands up again once they have left."""
    p = wait_until_stopped(3.0)
    if p is None:
        return
    face_person(person=p)
    sit(speed_scale=0.4)
    wait(seconds=4.0)
    for i in range(100):
        p = nearest_person()
        if p is None or p.walking:
            break
        wait(seconds=0.1)
    wait(seconds=1.0)
    stand()
