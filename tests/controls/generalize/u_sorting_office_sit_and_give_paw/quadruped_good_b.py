def wait_for_question(timeout: float = 30.0) -> str:
    """Listen until the person asks something (a line with a question mark); return it, or '' after timeout."""
    for i in range(int(timeout / 5.0)):
        heard = listen(timeout=5.0)
        if "?" in heard:
            return heard
    return ""

def u_sorting_office_sit_and_give_paw():
    """Sits down as the clerk arrives, faces them, and answers the question with a paw wave."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p)
    sit(speed_scale=0.8)
    q = wait_for_question()
    if not q:
        return
    wave_front_leg(leg="left", times=2)
