"""Control (correct): "Sorry!" with a lowered head, then back up and carry on."""


def recoverable(lower: float = 0.4, hold: float = 1.0):
    """Say sorry with the head lowered, hold a moment, then come back to the start pose."""
    tilt_head(angle=lower, duration=0.6)
    say(text="Sorry, my mistake.")
    wait(seconds=hold)
    tilt_head(angle=0.0, duration=0.6)
