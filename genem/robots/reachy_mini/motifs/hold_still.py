def hold_still(seconds: float = 2.0):
    """Hold still: freeze completely for a while (pause, stay quiet, do nothing).

    seconds: 0.0..30.0 s
    """
    wait(seconds=seconds)
