def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_baby_asleep_be_quiet():
    """A dim purple glow and a gentle paw lift, then lying down quietly."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="purple", brightness=0.2)
    wave_front_leg(leg="left", times=1)
    lie_down(speed_scale=0.3)
    leds_off()
