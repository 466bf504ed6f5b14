def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_child_shows_drawing_dont_approach():
    """Faces him once he has stopped, waves a paw twice and plays the happy sound."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
    play_sound(sound="happy")
    wait(seconds=1.0)
