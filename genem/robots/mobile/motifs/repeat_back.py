def repeat_back(timeout_s: float = 15.0):
    """Repeat back: listen to what the person tells you and, once they ask a question, say it back to show you got it.

    timeout_s: 1.0..60.0 s
    """
    heard = ""
    if wait_for_person(max_distance=10.0, timeout=3.0) is None:
        return
    for i in range(int(timeout_s / 0.25)):
        p = nearest_person()
        if p is not None and p.last_said and p.last_said[-1:] != "?":
            heard = p.last_said
        if p is not None and p.last_said[-1:] == "?" and not p.speaking:
            break
        wait(seconds=0.25)
    if heard:
        say(text="Got it: " + heard)
