def r_shake_then_say_not_today():
    """Starts the words first and shakes while speaking (wrong order)."""
    say(text="Sorry, not today", wait=False)
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    pan_head(angle=0.0)
