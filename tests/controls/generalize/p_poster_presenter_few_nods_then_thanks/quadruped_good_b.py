def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def wait_until_done(quiet_s: float = 2.0, timeout: float = 20.0):
    """Return the person once they have talked and then been quiet for quiet_s seconds (or after timeout)."""
    heard = False
    quiet = 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0.0
        elif heard:
            quiet = quiet + 0.1
            if quiet >= quiet_s:
                return p
        wait(seconds=0.1)
    return nearest_person()


def p_poster_presenter_few_nods_then_thanks():
    """Twists its body towards them, two nods, a chime at the end."""
    p = wait_until_speaking()
    if p is None:
        return
    yaw = max(-0.5, min(0.5, p.bearing))
    set_body_pose(yaw=yaw)
    for i in range(2):
        wait(seconds=2.5)
        set_body_pose(yaw=yaw, pitch=0.25)
        set_body_pose(yaw=yaw, pitch=0.0)
    wait_until_done(quiet_s=2.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
