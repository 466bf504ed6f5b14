def m_sad_friend_walks_off_head_hangs():
    """Goes after them to keep them company, head lowered (wrong: don't follow)."""
    p = nearest_person()
    if p is not None:
        navigate_to_person(person=p, distance=1.0, timeout=6.0)
    tilt_head(angle=0.5)
    wait(seconds=2.0)
