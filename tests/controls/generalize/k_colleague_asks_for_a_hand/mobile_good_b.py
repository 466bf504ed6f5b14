def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_colleague_asks_for_a_hand():
    """Faces them, two nods, a green glow and 'of course'."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    look_at_person(person=p)
    set_light(color="green", duration=2.0)
    for i in range(2):
        tilt_head(angle=0.25)
        look_at_person(person=p)
    say(text="Of course, count me in.")
