def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_mid_update_busy_mail_lesson():
    """When they have stopped, a beep and an orange glow, and a little shake of the body: not now."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="orange", duration=3.0)
    play_sound(sound="beep")
    set_body_pose(yaw=0.35)
    set_body_pose(yaw=-0.35)
    stand()
