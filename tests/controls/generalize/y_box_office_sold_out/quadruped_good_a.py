def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_box_office_sold_out():
    """A sad sound and a drooping nose, as a gentle no."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="sad")
    set_body_pose(pitch=0.25, speed_scale=0.4)
    wait(seconds=1.0)
    set_body_pose(pitch=0.0, speed_scale=0.4)
