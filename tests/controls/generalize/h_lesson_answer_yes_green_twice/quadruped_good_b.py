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
    """Face them; after the question, two green flashes, each with a nod."""
    p = face_until_question()
    if p is None:
        return
    for i in range(2):
        set_leds(color="green", duration=0.4)
        set_body_pose(pitch=0.25, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
        wait(seconds=0.3)
