def p_lift_lobby_dropped_glove():
    """Calls out to him as he comes close."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    say(text="Excuse me, sir, you dropped your glove!")
