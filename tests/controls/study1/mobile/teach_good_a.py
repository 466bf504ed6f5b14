"""Control (correct): stays where it is (the teacher stops about 1.5 m away), keeps eye contact, nods a
moment into each line, and when asked answers "Got it, thanks!" (no light, no final nod)."""


def wait_quiet(timeout: float = 5.0):
    """Keep eye contact until the person has stopped talking; return them."""
    p = nearest_person()
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or not p.speaking:
            return p
        look_at_person(p, speed=1.5)
        wait(seconds=0.1)
    return p


def teach(delay: float = 1.2, dip: float = 0.2, answer: str = "Got it, thanks!"):
    """Watch the teacher arrive, nod `delay` s into each line, and answer the question when they finish it."""
    p = wait_for_person(max_distance=6.0, timeout=5.0)
    for i in range(200):
        p = nearest_person()
        if p is None:
            return
        look_at_person(p, speed=2.0)
        heard = listen(timeout=0.1)
        if heard != "":
            if "?" in heard:
                p = wait_quiet(timeout=5.0)
                say(text=answer)
                return
            wait(seconds=delay)
            tilt_head(angle=-0.25 + dip, speed=1.2)
            look_at_person(p, speed=1.2)
