def wait_until_speaking(timeout: float = 10.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None

def y_memorial_head_bowed_while_speaking():
    """Raises its head at the first pause (wrong: before they have finished)."""
    p = wait_until_speaking()
    tilt_head(angle=0.45, speed=0.8)
    for i in range(150):
        p = nearest_person()
        if p is not None and not p.speaking:
            break
        wait(seconds=0.1)
    tilt_head(angle=0.0, speed=0.8)
    wait(seconds=3.0)
