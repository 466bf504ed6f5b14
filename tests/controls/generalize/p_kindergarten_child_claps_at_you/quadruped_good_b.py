def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_kindergarten_child_claps_at_you():
    """Faces the child, blinks pink and gives a body nod."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="pink", pattern="blink", duration=2.0)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
