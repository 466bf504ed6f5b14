def watch_until_question(timeout: float = 25.0):
    """Keep the eyes on the teacher until they have asked their question and stopped talking."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
            if "?" in p.last_said and not p.speaking:
                return p
        wait(seconds=0.1)
    return None


def h_lesson_answer_yes_green_twice():
    """After the question: a nod for yes and two green blinks."""
    p = watch_until_question()
    if p is None:
        return
    set_light(color="green", pattern="blink", duration=1.0)
    tilt_head(angle=0.35)
    look_at_person(person=p)
    wait(seconds=1.0)
