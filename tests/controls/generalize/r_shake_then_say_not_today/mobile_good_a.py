def r_shake_then_say_not_today():
    """Left, right, centre with the head, then the words."""
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    pan_head(angle=0.0)
    say(text="Sorry, not today")
