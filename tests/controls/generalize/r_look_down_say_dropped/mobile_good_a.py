def r_look_down_say_dropped():
    """Tilts the head down, says it, looks up again."""
    tilt_head(angle=0.5)
    say(text="Hmm, I seem to have dropped something")
    look_forward()
