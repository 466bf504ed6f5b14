def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_baby_asleep_be_quiet():
    """A very dim blue glow and a soft nod, the head then slightly lowered."""
    p = wait_until_stopped()
    if p is None:
        return
    set_light(color="blue", brightness=0.15)
    look_at_person(person=p, speed=0.8)
    tilt_head(angle=0.25, speed=0.6)
    tilt_head(angle=0.0, speed=0.6)
    wait(seconds=1.0)
    lights_off()
