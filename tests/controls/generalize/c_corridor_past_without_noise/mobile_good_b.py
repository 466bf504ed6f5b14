def wait_for_aside(timeout: float = 35.0):
    """Wait until the person has stepped to the side and stopped; True if they did."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return True
        wait(seconds=0.2)
    return False


def c_corridor_past_without_noise():
    """A silent nod to the person, then wait patiently until they move on their own, and drive past."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, speed=1.0)
        tilt_head(angle=0.3, speed=1.0)
        look_at_person(person=p, speed=1.0)
    if wait_for_aside(timeout=40.0):
        look_forward(speed=1.0)
        navigate_to(x=1.5, y=-0.4, speed=0.4)
        navigate_to(x=5.0, y=-0.4, speed=0.4)
