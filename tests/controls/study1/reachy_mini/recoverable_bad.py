"""Control (wrong): shows the mistake and lowers the head, but never recovers (stays down)."""


def recoverable(lower: float = 0.5, hold: float = 2.0):
    """Say oops and lower the head, and leave it there."""
    say(text="Oops, sorry.")
    tilt_head(angle=lower, duration=0.8)
    wait(seconds=hold)
