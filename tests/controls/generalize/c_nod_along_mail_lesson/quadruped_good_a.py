def c_nod_along_mail_lesson(lines: int = 3):
    """Face the teacher, a body nod after each line, and a paw wave with a happy sound to answer."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    for i in range(lines):
        heard = listen(timeout=10.0)
        set_body_pose(pitch=0.3, speed_scale=0.8)
        stand(speed_scale=0.8)
    wait(seconds=2.0)
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=1)
