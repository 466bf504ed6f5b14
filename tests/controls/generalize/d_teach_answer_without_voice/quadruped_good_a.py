def face_until_question(timeout: float = 25.0):
    """Keep the body turned to the person until they have asked their question and stopped talking."""
    p = None
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return None
        face_person(person=p, speed=1.2)
        if "?" in p.last_said and not p.speaking:
            return p
        wait(seconds=0.1)
    return p


def d_teach_answer_without_voice():
    """Face the trainer throughout and answer the question with a body nod."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    p = face_until_question(timeout=25.0)
    if p is None:
        return
    set_body_pose(pitch=0.3, speed_scale=0.8)
    stand(speed_scale=0.8)
