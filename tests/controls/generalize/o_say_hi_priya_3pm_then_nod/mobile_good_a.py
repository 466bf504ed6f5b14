def o_say_hi_priya_3pm_then_nod():
    """Says the line, then one nod."""
    say(text="Hi Priya, your 3 pm is here.")
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
