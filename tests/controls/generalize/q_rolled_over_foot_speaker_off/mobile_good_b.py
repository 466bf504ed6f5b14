def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_rolled_over_foot_speaker_off():
    """Backs off a little, then two slow bows of the head with a dim blue light."""
    p = wait_until_stopped()
    if p is None:
        return
    move_forward(distance=-0.2, speed=0.2)
    set_light(color="blue", brightness=0.3, duration=4.0)
    for i in range(2):
        tilt_head(angle=0.35, speed=0.5)
        tilt_head(angle=0.0, speed=0.5)
