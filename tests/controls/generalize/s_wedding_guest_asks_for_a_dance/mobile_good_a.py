def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_wedding_guest_asks_for_a_dance():
    """Accepts, then sways the base left and right twice with the head swinging the other way."""
    p = wait_until_stopped()
    if p is None:
        return
    say(text="I'd love to!")
    for i in range(2):
        pan_head(angle=-0.4, speed=1.5)
        rotate(angle=0.5, speed=1.0)
        pan_head(angle=0.4, speed=1.5)
        rotate(angle=-0.5, speed=1.0)
    look_at_person(person=p)
