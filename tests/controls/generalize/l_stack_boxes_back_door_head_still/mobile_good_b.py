def wait_until_stopped(distance: float = 2.5, timeout: float = 10.0):
    """Return the person once they have come within distance and stopped walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def l_stack_boxes_back_door_head_still():
    """Turns its base to face him (the head stays put), then asks."""
    p = wait_until_stopped(3.0)
    if p is None:
        return
    face_person(person=p, speed=0.8)
    say(text="Thanks for bringing those! Please stack all 3 boxes by the back door.")
