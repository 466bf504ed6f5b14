def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_child_shows_drawing_dont_approach():
    """Turns on the spot to face him, the happy sound and a pink glow, no words."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p, speed=0.5)
    look_at_person(person=p)
    play_sound(sound="happy")
    set_light(color="pink", pattern="pulse", duration=3.0)
    wait(seconds=3.0)
