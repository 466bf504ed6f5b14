def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_cinema_foyer_dropped_ticket():
    """Tips its nose down at the ticket and blinks green."""
    p = wait_until_stopped()
    if p is None:
        return
    set_body_pose(pitch=0.35)
    set_leds(color="green", pattern="blink", duration=1.5)
    wait(seconds=2.0)
    stand()
