def i_phone_call_still_then_nod():
    """Nods along during the call (wrong: it was not to move until they had hung up)."""
    for i in range(3):
        listen(timeout=8.0)
        tilt_head(angle=0.25)
        tilt_head(angle=0.0)
