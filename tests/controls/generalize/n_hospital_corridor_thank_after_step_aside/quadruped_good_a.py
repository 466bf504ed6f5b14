def wait_until_aside(timeout: float = 15.0):
    """Return the person once they are stepping aside or have stepped out of the middle, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.walking or abs(p.y) > 0.5):
            return p
        wait(seconds=0.1)
    return None


def n_hospital_corridor_thank_after_step_aside():
    """A beep to ask, a happy sound once they step aside, then walks past."""
    walk(distance=0.6)
    play_sound(sound="beep")
    p = wait_until_aside()
    if p is not None:
        play_sound(sound="happy")
    wait(seconds=1.0)
    navigate_to(x=4.5, y=-0.4)
