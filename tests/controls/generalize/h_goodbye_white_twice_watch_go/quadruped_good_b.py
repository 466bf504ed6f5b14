def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def h_goodbye_white_twice_watch_go():
    """Two white flashes by hand, then the body's yaw follows them."""
    p = wait_until_leaving()
    if p is None:
        return
    for i in range(2):
        set_leds(color="white", duration=0.3)
        wait(seconds=0.6)
    for i in range(160):
        p = nearest_person()
        if p is None:
            break
        set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), speed_scale=0.8)
        wait(seconds=0.1)
