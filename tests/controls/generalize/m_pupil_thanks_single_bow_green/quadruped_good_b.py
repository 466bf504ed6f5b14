def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_pupil_thanks_single_bow_green():
    """Turns to them, a slow bow dipping the body, then a two-second green glow."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_body_pose(height=-0.05, pitch=0.35, speed_scale=0.4)
    set_body_pose(speed_scale=0.4)
    set_leds(color="green", brightness=0.7, duration=2.0)
    wait(seconds=2.2)
