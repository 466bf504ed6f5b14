def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_colleague_asks_for_a_hand():
    """A paw wave and a green glow."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="green", duration=2.5)
    wave_front_leg(leg="left", times=2)
    wait(seconds=1.0)
