def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_stopped_and_staring():
    """Faces them, a nod, a pink glow and the happy sound."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    look_at_person(person=p)
    set_light(color="pink", pattern="pulse", duration=2.0)
    play_sound(sound="happy")
    tilt_head(angle=0.25)
    look_at_person(person=p)
    wait(seconds=1.0)
