def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_cinema_foyer_dropped_ticket():
    """Lowers its body and nose to peer at the floor, with a cyan flash."""
    p = wait_until_stopped()
    if p is None:
        return
    set_body_pose(height=-0.1, pitch=0.25, speed_scale=0.5)
    set_leds(color="cyan", duration=1.0)
    wait(seconds=1.2)
    set_body_pose()
