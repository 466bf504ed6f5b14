def e_tell_lab_closes_at_four():
    """The closing without the time (wrong: it leaves out when)."""
    say(text="Everyone, the lab is closing early today.")
