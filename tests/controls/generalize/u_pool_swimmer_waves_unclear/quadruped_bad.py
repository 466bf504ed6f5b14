def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_pool_swimmer_waves_unclear():
    """Waves a paw back and turns away to carry on with its rounds (wrong: it never looks to check)."""
    p = wait_until_waving()
    if p is None:
        return
    wave_front_leg(leg="right", times=1)
    rotate(angle=-1.2)
    wait(seconds=1.0)
