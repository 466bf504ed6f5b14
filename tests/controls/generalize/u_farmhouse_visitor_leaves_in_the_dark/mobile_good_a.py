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
    """Lights up white as the visitor sets off and switches off once they're round the corner."""
    p = wait_until_walking()
    if p is None:
        return
    set_light(color="white")
    wait_until_round_the_corner()
    lights_off()
    wait(seconds=0.5)
