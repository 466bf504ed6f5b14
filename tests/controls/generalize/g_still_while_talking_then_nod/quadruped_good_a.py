def g_still_while_talking_then_nod():
    """Face them once and hold still; when they have been quiet a moment after speaking, one body nod."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    heard, quiet = False, 0.0
    for i in range(250):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            heard, quiet = True, 0.0
        else:
            quiet += 0.1
        if heard and quiet >= 1.2:
            break
        wait(seconds=0.1)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
