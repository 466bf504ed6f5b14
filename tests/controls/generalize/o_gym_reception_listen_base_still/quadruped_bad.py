def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None



def o_gym_reception_listen_base_still():
    """Turns its base to face them, then nods along (wrong: the base must not move at all)."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    for i in range(3):
        wait(seconds=2.0)
        set_body_pose(pitch=0.2)
        set_body_pose(pitch=0.0)
