def listen_and_nod(seconds: float = 6.0):
    """Listen and nod: face the person and nod gently now and then while they talk, to show attention.

    seconds: 2.0..30.0 s
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    n = max(1, int(seconds // 3))
    for i in range(n):
        wait(seconds=max(0.0, seconds / n - 0.8))
        set_body_pose(pitch=0.2, speed_scale=0.5)
        set_body_pose(pitch=0.0, speed_scale=0.5)
