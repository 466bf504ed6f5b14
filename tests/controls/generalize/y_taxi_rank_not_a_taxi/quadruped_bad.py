def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_taxi_rank_not_a_taxi():
    """Walks up to her and pulls up in front of her like a cab (wrong: acts the taxi, no sign)."""
    p = wait_until_waving()
    if p is None:
        return
    navigate_to(x=p.x - 1.2, y=p.y - 0.5, speed=0.6)
    wait(seconds=1.0)
