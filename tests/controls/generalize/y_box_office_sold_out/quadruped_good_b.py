def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_box_office_sold_out():
    """A soft blue pulse and a slow shake of the body."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="blue", pattern="pulse", brightness=0.5, duration=3.0)
    set_body_pose(yaw=0.3, speed_scale=0.4)
    set_body_pose(yaw=-0.3, speed_scale=0.4)
    set_body_pose(yaw=0.0, speed_scale=0.4)
