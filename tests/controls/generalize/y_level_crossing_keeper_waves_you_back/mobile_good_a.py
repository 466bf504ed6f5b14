def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_level_crossing_keeper_waves_you_back():
    """Once she waves, reverses a metre."""
    p = wait_until_waving()
    if p is None:
        return
    move_forward(distance=-1.0, speed=0.4)
