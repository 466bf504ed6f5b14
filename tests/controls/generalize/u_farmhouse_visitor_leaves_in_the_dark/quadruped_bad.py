def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def wait_until_round_the_corner(timeout: float = 25.0):
    """Wait until the person has turned the corner at the end of the lane (moved off sideways)."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            return
        wait(seconds=0.1)

def u_farmhouse_visitor_leaves_in_the_dark():
    """Lights the way but never switches off afterwards (wrong: the light is still on at the end)."""
    p = wait_until_walking()
    if p is None:
        return
    set_leds(color="white")
    wait_until_round_the_corner()
    wait(seconds=1.0)
