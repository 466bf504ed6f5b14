def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_pool_lifeguard_warns_off_the_edge():
    """Backs off 40 cm first, then nods and says thanks."""
    p = wait_until_stopped()
    if p is None:
        return
    move_forward(distance=-0.4, speed=0.2)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="Thanks, I'll keep clear of the edge.")
