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
    """Face the teacher; after the question, a body nod and two green flashes."""
    p = face_until_question()
    if p is None:
        return
    set_leds(color="green", pattern="blink", duration=1.0)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    wait(seconds=0.5)
