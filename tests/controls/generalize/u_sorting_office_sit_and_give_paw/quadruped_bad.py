def wait_for_question(timeout: float = 30.0) -> str:
    """Listen until the person asks something (a line with a question mark); return it, or '' after timeout."""
    for i in range(int(timeout / 5.0)):
        heard = listen(timeout=5.0)
        if "?" in heard:
            return heard
    return ""

def u_sorting_office_sit_and_give_paw():
    """Stands through the lesson and only gives its paw at the question (wrong: it never sits)."""
    q = wait_for_question()
    if not q:
        return
    raise_front_leg(leg="right", height=0.2)
    wait(seconds=1.5)
    lower_front_leg(leg="right")
