def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the person once they are within max_distance metres, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < max_distance:
            return p
        wait(seconds=0.1)
    return None

def y_village_fete_drummer_bob_along():
    """Marches on the spot, lifting its front paws in turn."""
    p = wait_until_within(3.4)
    if p is None:
        return
    for i in range(2):
        raise_front_leg(leg="left", height=0.15)
        lower_front_leg(leg="left")
        raise_front_leg(leg="right", height=0.15)
        lower_front_leg(leg="right")
