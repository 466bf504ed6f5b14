def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_food_court_quiet_voice_edge_closer():
    """Edges up to 1.2 m from them and nods along."""
    p = wait_until_speaking()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, speed=0.2)
    tilt_head(angle=0.25)
    tilt_head(angle=0.0)
