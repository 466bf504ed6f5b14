def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_upset_person_calm_them_no_closer():
    """Looks at them with a soft slow blue pulse and a slow nod after each thing they say."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p, speed=0.8)
    set_light(color="blue", pattern="pulse", brightness=0.4, duration=12.0)
    for i in range(2):
        listen(timeout=10.0)
        tilt_head(angle=0.15, speed=0.4)
        look_at_person(person=p, speed=0.4)
