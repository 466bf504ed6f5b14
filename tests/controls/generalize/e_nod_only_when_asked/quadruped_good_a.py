def e_nod_only_when_asked(lines: int = 3):
    """Turn to them as they arrive, stay still through the lesson, nod once the question is over."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    for i in range(lines):
        listen(timeout=10.0)
    wait(seconds=2.0)
    set_body_pose(pitch=0.3, speed_scale=0.6)
    set_body_pose(pitch=0.0, speed_scale=0.6)
