def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def l_free_sample_shopper_rushing_past():
    """Looks at the shopper as they come close and offers a sample."""
    p = wait_until_near(3.2)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    say(text="Would you like to try a free sample?", wait=False)
    wait(seconds=2.0)
