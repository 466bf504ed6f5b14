def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_restaurant_diner_waves_couple_of_minutes():
    """A body nod and a yellow glow."""
    p = wait_until_waving()
    if p is None:
        return
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
    set_leds(color="yellow", duration=3.0)
    wait(seconds=3.0)
