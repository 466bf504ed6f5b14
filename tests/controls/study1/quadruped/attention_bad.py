"""Control (wrong): faces the speaker but stays still the whole time, with a single nod only after they
have finished: no active listening."""


def attention(pitch: float = 0.25, timeout: float = 15.0):
    """Face the speaker, wait until they have been quiet for a second, then nod once."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    quiet = 0.0
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None:
            break
        if p.speaking:
            quiet = 0.0
        else:
            quiet = quiet + 0.2
            if quiet >= 1.0 and i > 20:
                break
        wait(seconds=0.2)
    set_body_pose(pitch=pitch, speed_scale=0.6)
    set_body_pose(pitch=0.0, speed_scale=0.6)
