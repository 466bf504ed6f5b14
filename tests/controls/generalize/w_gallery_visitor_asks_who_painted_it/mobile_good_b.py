def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_gallery_visitor_asks_who_painted_it():
    """Glances back over its shoulder at the canvas, then turns to the visitor and tells them."""
    p = wait_until_stopped()
    if p is None:
        return
    pan_head(angle=2.0, speed=2.0)
    wait(seconds=0.5)
    look_at_person(person=p, speed=2.0)
    say(text="It's a Marsh. Lena Marsh lives just down the road, actually.")
