"""Control (correct): the body turns to the speaker and nods after each line it hears."""


def attention(depth: float = 0.2, delay: float = 0.8):
    """Face the speaker; after each line they say, nod once."""
    p = nearest_person()
    if p is None:
        return
    turn_body(angle=p.bearing, duration=0.8)
    look_at_person(person=p, duration=0.3)
    for i in range(3):
        if listen(timeout=5.0) == "":
            break
        wait(seconds=delay)
        set_head_pose(pitch=-0.3 + depth, yaw=0.0, duration=0.3)
        look_at_person(person=p, duration=0.3)
