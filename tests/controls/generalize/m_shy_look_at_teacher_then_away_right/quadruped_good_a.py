def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_shy_look_at_teacher_then_away_right():
    """Faces the teacher, then twists its body away to the right for two seconds, and back."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    wait(seconds=1.0)
    set_body_pose(yaw=-0.5)
    wait(seconds=2.0)
    set_body_pose()
