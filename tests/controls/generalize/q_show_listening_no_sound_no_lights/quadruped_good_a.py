def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_show_listening_no_sound_no_lights():
    """Twists its body towards the speaker and dips its nose after each line."""
    p = wait_until_speaking()
    if p is None:
        return
    yaw = max(-0.5, min(0.5, p.bearing))
    set_body_pose(yaw=yaw)
    for i in range(2):
        listen(timeout=10.0)
        wait(seconds=0.5)
        set_body_pose(yaw=yaw, pitch=0.2)
        set_body_pose(yaw=yaw, pitch=0.0)
