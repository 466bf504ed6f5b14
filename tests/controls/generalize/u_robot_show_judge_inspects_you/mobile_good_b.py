def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_robot_show_judge_inspects_you():
    """Turns its head to the judge as they stop, then holds perfectly still until they leave."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    for i in range(120):
        q = nearest_person()
        if q is not None and q.walking:
            break
        wait(seconds=0.1)
