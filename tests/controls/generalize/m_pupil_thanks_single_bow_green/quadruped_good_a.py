def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_pupil_thanks_single_bow_green():
    """Once they have stopped: green LEDs and one body bow."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="green")
    set_body_pose(pitch=0.3)
    stand()
    wait(seconds=1.0)
