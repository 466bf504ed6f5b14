"""Control (correct): keeps eye contact and nods a moment after each new line it hears (no light, base still)."""


def attention(delay: float = 1.5, dip: float = 0.2, lines: int = 3):
    """Look at the speaker; for each of `lines` lines, nod `delay` s after it starts; keep looking at them."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    for i in range(lines):
        heard = listen(timeout=6.0)
        if heard == "":
            break
        wait(seconds=delay)
        tilt_head(angle=-0.25 + dip, speed=1.0)
        look_at_person(p, speed=1.0)
    wait(seconds=2.5)
