def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the person once they are within max_distance metres, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < max_distance:
            return p
        wait(seconds=0.1)
    return None

def y_flower_market_pots_cant_see():
    """Calls out a warning and backs off."""
    p = wait_until_within(3.5)
    if p is None:
        return
    say(text="Careful, there's a robot here!", wait=False)
    move_forward(distance=-0.6, speed=0.4)
