def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_pottery_class_lopsided_vase():
    """A soft pink pulse and an approving nod of the body."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="pink", pattern="pulse", brightness=0.7, duration=3.0)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
    wait(seconds=1.0)
