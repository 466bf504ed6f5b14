def o_cinema_foyer_private_phone_call():
    """Turns its whole base to the right, waits out the call, then turns back."""
    rotate(angle=-0.7)
    wait(seconds=11.0)
    rotate(angle=0.7)
