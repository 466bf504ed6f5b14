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
    """Bows its head from the start, and once they've finished, raises it and looks at them."""
    tilt_head(angle=0.5, speed=1.0)
    p = wait_until_done_talking(quiet_s=1.2)
    tilt_head(angle=0.0, speed=0.8)
    if p is not None:
        look_at_person(person=p)
