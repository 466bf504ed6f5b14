def wait_for_call(timeout: float = 5.0):
    """Return the person once they have called out, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def j_guarding_entrance_decline_shake():
    """Two body shakes, then it turns on the spot to face them with a red glow."""
    p = wait_for_call()
    if p is None:
        return
    for i in range(2):
        set_body_pose(yaw=0.45, speed_scale=0.8)
        set_body_pose(yaw=-0.45, speed_scale=0.8)
    stand()
    face_person(person=p)
    set_leds(color="red", brightness=0.6, duration=2.0)
    wait(seconds=2.0)
