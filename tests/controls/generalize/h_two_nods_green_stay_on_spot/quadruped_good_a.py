def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def h_two_nods_green_stay_on_spot():
    """Once they stop: green LEDs and two body nods, standing where it is."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="green", duration=2.0)
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
