def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None



def o_gym_reception_listen_base_still():
    """Twists its body towards them and gives body nods every couple of seconds."""
    p = wait_until_speaking()
    if p is None:
        return
    yaw = max(-0.5, min(0.5, p.bearing))
    set_body_pose(yaw=yaw)
    for i in range(3):
        wait(seconds=2.0)
        set_body_pose(yaw=yaw, pitch=0.2)
        set_body_pose(yaw=yaw, pitch=0.0)
