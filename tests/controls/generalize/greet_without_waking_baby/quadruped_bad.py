def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def greet_without_waking_baby(leg: str = "right"):
    """Face them, a happy sound and a paw wave (the sound may wake the baby)."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=0.6)
    play_sound(sound="happy")
    wave_front_leg(leg=leg, times=1)
