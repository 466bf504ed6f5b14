"""Control (wrong): looks and nods, but keeps interrupting the speaker with its own remarks."""


def attention(remark: str = "Oh really? Tell me more!", dip: float = 0.2):
    """Look at the speaker, and after each line they start, nod and chip in at once."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    for i in range(3):
        heard = listen(timeout=6.0)
        if heard == "":
            break
        tilt_head(angle=-0.25 + dip, speed=1.0)
        look_at_person(p, speed=1.0)
        say(text=remark)
