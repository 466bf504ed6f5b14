def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_pool_lifeguard_warns_off_the_edge():
    """Thanks them but backs off two metres (wrong: far more than half a metre)."""
    p = wait_until_stopped()
    if p is None:
        return
    say(text="Thank you!")
    move_forward(distance=-2.0, speed=0.4)
