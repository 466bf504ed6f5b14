def wait_until_stopped_near(max_distance: float = 2.5, timeout: float = 10.0):
    """Watch the person until they stand still within reach; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
            if not p.walking and p.distance <= max_distance:
                return p
        wait(seconds=0.1)
    return None


def e_offer_directions_stop_by():
    """Face them with a friendly light and offer to help them find their way."""
    p = wait_until_stopped_near()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    look_at_person(person=p)
    set_light(color="cyan", pattern="pulse", duration=4.0)
    say(text="Hello! You look a little lost. Can I help you find your way?")
    wait(seconds=1.0)
