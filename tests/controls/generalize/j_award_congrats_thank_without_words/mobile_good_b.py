def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_award_congrats_thank_without_words():
    """Turns on the spot to face them, glows a warm pulsing yellow and bows its head."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_light(color="yellow", pattern="pulse", duration=3.0)
    tilt_head(angle=0.4, speed=0.8)
    wait(seconds=0.8)
    tilt_head(angle=0.0, speed=0.8)
