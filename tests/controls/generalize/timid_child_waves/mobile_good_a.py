def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def timid_child_waves(greeting: str = "Hi there!", nod_depth: float = 0.2):
    """When the child waves: look at them, a small slow nod, a soft pink light and a gentle hello."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    set_light(color="pink", pattern="solid", brightness=0.4, duration=4.0)
    tilt_head(angle=nod_depth, speed=0.8)
    look_at_person(person=p, speed=0.8)
    say(text=greeting, wait=False)
    wait(seconds=1.5)
