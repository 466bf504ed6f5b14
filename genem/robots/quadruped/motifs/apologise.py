def apologise(seconds: float = 2.0):
    """Apologise: say sorry without words, humbly (the body sinks low with the nose down, holds, and rises).

    seconds: 0.5..10.0 s
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    set_body_pose(height=-0.1, pitch=0.25, speed_scale=0.4)
    wait(seconds=seconds)
    stand(speed_scale=0.5)
