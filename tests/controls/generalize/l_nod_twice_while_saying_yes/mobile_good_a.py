def l_nod_twice_while_saying_yes():
    """Starts speaking without waiting, and nods twice while the words play."""
    say(text="Yes, yes, I hear you!", wait=False)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
