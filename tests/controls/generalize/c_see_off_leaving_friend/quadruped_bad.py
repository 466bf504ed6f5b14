def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def c_see_off_leaving_friend():
    """Turn away and lie down once they go (wrong: no farewell, and it does not watch them leave)."""
    p = wait_until_walking(timeout=5.0)
    rotate(angle=math.pi, speed=1.0)
    lie_down(speed_scale=0.6)
    wait(seconds=3.0)
