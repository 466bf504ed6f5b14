def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_cleaner_thanks_stay_dark():
    """Turns on the spot to face them, plays the happy sound and gives two small nods, no words."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    play_sound(sound="happy")
    for i in range(2):
        tilt_head(angle=0.25, speed=1.0)
        tilt_head(angle=0.0, speed=1.0)
    wait(seconds=1.0)
