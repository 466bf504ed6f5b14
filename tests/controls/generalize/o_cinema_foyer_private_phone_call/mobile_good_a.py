def o_cinema_foyer_private_phone_call():
    """Turns its head well off to the right straight away and keeps it there until the call is over."""
    pan_head(angle=-0.8)
    wait(seconds=10.5)
    look_forward()
