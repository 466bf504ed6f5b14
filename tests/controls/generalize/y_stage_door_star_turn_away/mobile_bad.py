def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_stage_door_star_turn_away():
    """Turns its base away but looks back over its shoulder at her (wrong: still watching)."""
    p = wait_until_walking()
    if p is None:
        return
    rotate(angle=3.1416)
    pan_head(angle=2.6)
    wait(seconds=5.0)
