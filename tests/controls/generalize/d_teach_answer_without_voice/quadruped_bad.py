def d_teach_answer_without_voice():
    """A nod as the trainer arrives, then it just stands (wrong: no answer to the question)."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    set_body_pose(pitch=0.3, speed_scale=0.8)
    stand(speed_scale=0.8)
    wait(seconds=8.0)
