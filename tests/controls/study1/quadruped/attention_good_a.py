"""Control (correct): faces the speaker and gives a body nod a moment after each new line it hears."""


def attention(delay: float = 1.5, pitch: float = 0.2, lines: int = 3):
    """Face the speaker; for each of `lines` lines, nod `delay` s after it starts."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    for i in range(lines):
        heard = listen(timeout=6.0)
        if heard == "":
            break
        wait(seconds=delay)
        set_body_pose(pitch=pitch, speed_scale=0.5)
        set_body_pose(pitch=0.0, speed_scale=0.5)
    wait(seconds=2.5)
