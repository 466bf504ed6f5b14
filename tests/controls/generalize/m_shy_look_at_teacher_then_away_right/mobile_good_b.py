def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_shy_look_at_teacher_then_away_right():
    """Turns to face the teacher, then looks away to the right and a little down, blushing pink."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    wait(seconds=1.5)
    set_light(color="pink", brightness=0.4, duration=2.5)
    pan_head(angle=-0.55, speed=1.0)
    tilt_head(angle=0.2, speed=1.0)
    wait(seconds=1.5)
    look_forward(speed=1.0)
