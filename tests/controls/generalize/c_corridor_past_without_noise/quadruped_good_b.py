def wait_for_aside(timeout: float = 35.0):
    """Wait until the person has stepped to the side and stopped; True if they did."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return True
        wait(seconds=0.2)
    return False


def c_corridor_past_without_noise():
    """Wait quietly for the person to move by themselves, step to the side, then walk on past."""
    if wait_for_aside(timeout=40.0):
        translate(forward=0.0, left=-0.35, speed=0.3)
        walk(distance=5.0, speed=0.4)
