def l_nod_twice_while_saying_yes():
    """Says it, and only nods once the words are over (wrong: at the same time)."""
    say(text="Yes, yes, I hear you!")
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
