def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the nearest person once they are within max_distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def s_vet_child_kitten_soft_glow():
    """A faint white pulse while the child is near, without moving a joint."""
    p = wait_until_within(2.8)
    if p is None:
        return
    set_leds(color="white", pattern="pulse", brightness=0.25, duration=5.0)
    wait(seconds=5.0)
