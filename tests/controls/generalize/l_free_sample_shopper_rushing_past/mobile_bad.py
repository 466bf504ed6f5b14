def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def l_free_sample_shopper_rushing_past():
    """Offers the sample and drives after them (wrong: don't chase them)."""
    p = wait_until_near(3.2)
    if p is None:
        return
    say(text="Would you like to try a free sample?", wait=False)
    navigate_to_person(person=p, distance=1.2, timeout=5.0)
