def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_graduation_wave_congratulate():
    """Faces her, waves a paw and plays the happy sound."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=3)
    play_sound(sound="happy")
