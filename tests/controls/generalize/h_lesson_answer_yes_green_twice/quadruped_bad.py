def face_until_question(timeout: float = 25.0):
    """Keep facing the teacher until they have asked their question and stopped talking."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=1.0)
            if "?" in p.last_said and not p.speaking:
                return p
        wait(seconds=0.1)
    return None


def h_lesson_answer_yes_green_twice():
    """Flashes green twice after the first line, long before the question, then nods (wrong: only when asked)."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.last_said:
            break
        wait(seconds=0.1)
    set_leds(color="green", pattern="blink", duration=1.0)
    p = face_until_question()
    if p is None:
        return
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
