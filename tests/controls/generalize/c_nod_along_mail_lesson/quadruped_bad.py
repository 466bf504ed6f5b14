def c_nod_along_mail_lesson():
    """A nod of greeting as the teacher arrives, then stillness (wrong: no nod while they explain, no answer)."""
    set_body_pose(pitch=0.3, speed_scale=0.8)
    stand(speed_scale=0.8)
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    wait(seconds=8.0)
