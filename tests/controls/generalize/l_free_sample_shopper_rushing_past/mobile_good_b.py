def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def l_free_sample_shopper_rushing_past():
    """Turns on the spot towards them and calls out the offer."""
    p = wait_until_near(3.5)
    if p is None:
        return
    say(text="Free samples here! Fancy a taste?", wait=False)
    face_person(person=p, speed=1.2)
    wait(seconds=1.0)
