def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_robot_show_judge_inspects_you():
    """Nods at the judge every couple of seconds to show it is alive (wrong: fidgeting)."""
    p = wait_until_stopped()
    if p is None:
        return
    for i in range(4):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
        wait(seconds=1.5)
