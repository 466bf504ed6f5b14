def wait_until_speaking(timeout: float = 10.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None

def wait_until_done_talking(quiet_s: float = 1.5, timeout: float = 30.0):
    """Wait until the person has talked and then been quiet for quiet_s seconds; return them or None."""
    heard = False
    quiet = 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0.0
        elif heard:
            quiet = quiet + 0.1
            if quiet >= quiet_s:
                return p
        wait(seconds=0.1)
    return None

def y_memorial_head_bowed_while_speaking():
    """Bows its head once they start speaking, and raises it when they're done."""
    p = wait_until_speaking()
    tilt_head(angle=0.45, speed=0.8)
    p = wait_until_done_talking()
    tilt_head(angle=0.0, speed=0.8)
