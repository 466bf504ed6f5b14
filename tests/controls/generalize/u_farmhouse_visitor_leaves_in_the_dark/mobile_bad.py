def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def u_farmhouse_visitor_leaves_in_the_dark():
    """Flashes white twice as a goodbye and leaves it at that (wrong: the lane stays dark)."""
    p = wait_until_walking()
    if p is None:
        return
    set_light(color="white", duration=0.5)
    wait(seconds=1.0)
    set_light(color="white", duration=0.5)
    wait(seconds=1.0)
