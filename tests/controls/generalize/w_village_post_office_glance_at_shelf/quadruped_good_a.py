def wait_for_words(word: str, timeout: float = 20.0):
    """Wait until the person's last words contain word; return them or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and word in p.last_said:
            return p
        wait(seconds=0.1)
    return None

def w_village_post_office_glance_at_shelf():
    """At the line about parcels, twists its body to the right, then back."""
    q = wait_for_words("parcels")
    if q is None:
        return
    set_body_pose(yaw=-0.5)
    wait(seconds=1.0)
    set_body_pose()
    wait(seconds=5.0)
