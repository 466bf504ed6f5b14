def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_award_congrats_thank_without_words():
    """Once they have stopped: eye contact, the happy sound and a nod."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    play_sound(sound="happy")
    tilt_head(angle=0.1, speed=1.0)
    look_at_person(person=p, speed=1.0)
    tilt_head(angle=0.25, speed=1.0)
    look_at_person(person=p, speed=1.0)
