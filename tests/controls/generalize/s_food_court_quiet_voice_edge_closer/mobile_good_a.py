def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_food_court_quiet_voice_edge_closer():
    """Turns to them and rolls 30 cm closer, slowly, then listens."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    move_forward(distance=0.3, speed=0.15)
    look_at_person(person=p)
    listen(timeout=10.0)
