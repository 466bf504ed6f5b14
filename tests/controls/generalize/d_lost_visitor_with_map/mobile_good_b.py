def wait_until_stopped(near: float = 2.5, timeout: float = 15.0):
    """Wait until the person has come near and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= near and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_lost_visitor_with_map():
    """Turn the base to face them, a soft blue light and a tilt of the head, and ask where they are going."""
    p = wait_until_stopped(near=2.5, timeout=15.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    look_at_person(person=p, speed=1.5)
    set_light(color="blue", pattern="pulse", brightness=0.5, duration=4.0)
    say(text="Where are you looking for? I can show you the way.")
    wait(seconds=1.5)
