def n_post_room_didnt_follow_answer_no():
    """Faces the colleague, then after the question two slow shakes of the body."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is not None:
        face_person(person=p)
    for i in range(5):
        heard = listen(timeout=10.0)
        if "?" in heard or heard == "":
            break
    wait(seconds=1.0)
    for i in range(2):
        set_body_pose(yaw=0.35, speed_scale=0.5)
        set_body_pose(yaw=-0.35, speed_scale=0.5)
    set_body_pose(speed_scale=0.5)
