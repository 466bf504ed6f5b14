def p_lift_lobby_dropped_glove():
    """Goes to fetch the glove: it leaves its spot."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    say(text="Excuse me, you dropped your glove!")
    move_forward(distance=1.2)
