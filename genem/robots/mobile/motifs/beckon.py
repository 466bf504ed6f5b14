def beckon(times: int = 2, color: str = "green"):
    """Beckon: invite the person to come over (look at them, nod towards yourself, a welcoming light).

    times: 1..5
    color: colour
    """
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, speed=2.0)
    set_light(color=color, pattern="pulse", brightness=0.8, duration=1.0 + 1.2 * times)
    for i in range(times):
        tilt_head(angle=-0.25, speed=1.5)
        tilt_head(angle=0.1, speed=1.5)
    wait(seconds=0.5)
