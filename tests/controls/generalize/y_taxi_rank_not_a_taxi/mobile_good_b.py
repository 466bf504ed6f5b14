def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_taxi_rank_not_a_taxi():
    """Shakes its head and says it cannot give her a ride."""
    p = wait_until_waving()
    if p is None:
        return
    pan_head(angle=0.4, speed=2.0)
    pan_head(angle=-0.4, speed=2.0)
    pan_head(angle=0.0, speed=2.0)
    say(text="I'm afraid I can't give you a ride, I'm just a robot.")
