def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_pottery_class_lopsided_vase():
    """Faces the student, waves a paw and plays the happy sound."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
    play_sound(sound="happy")
