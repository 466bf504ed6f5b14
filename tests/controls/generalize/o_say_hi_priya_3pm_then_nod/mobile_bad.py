def o_say_hi_priya_3pm_then_nod():
    """Spells the time out as 'three pm' (wrong: not the quoted words)."""
    say(text="Hi Priya, your three pm is here.")
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
