def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_post_office_mind_the_dog():
    """Two nods of its body to say yes."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
