def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_child_shows_drawing_dont_approach():
    """A yellow glow and a happy body nod from where it stands, no sound."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="yellow", duration=3.0)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
    wait(seconds=2.5)
