def hold_still(seconds: float = 2.0):
    """Hold still: freeze completely and silently for a while (pause, stay quiet, do nothing), e.g. while being
    inspected.

    seconds: 0.1..30.0 s
    """
    wait(seconds=seconds)
