def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_level_crossing_keeper_waves_you_back():
    """Looks at her, nods, then reverses slowly a metre and waits there."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    move_forward(distance=-1.0, speed=0.3)
    wait(seconds=1.0)
