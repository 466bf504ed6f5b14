def wait_until_away(metres: float, timeout: float = 20.0):
    """Return the person once they are at least ``metres`` away, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance >= metres:
            return p
        wait(seconds=0.1)
    return None

def u_playground_shy_boy_wanders_off():
    """Watches him go, and once he's 3.5 m off gives a nod and a little green glow."""
    p = wait_until_away(3.5)
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    set_light(color="green", duration=1.5)
    wait(seconds=1.5)
