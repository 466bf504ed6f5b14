def l_till_with_you_in_a_minute():
    """A quick nod and 'just a moment' as they come up to the till (within 2 m)."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    say(text="Just a moment please, I'll be right with you.", wait=False)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    wait(seconds=2.0)
