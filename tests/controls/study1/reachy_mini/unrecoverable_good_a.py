"""Control (correct): "I'm sorry, I can't do it" and the head drops and stays down."""


def unrecoverable(depth: float = 0.5, hold: float = 3.0):
    """Say it cannot be done, then hang the head and stay that way."""
    say(text="I'm sorry, I can't do it.")
    tilt_head(angle=depth, duration=1.5)
    wait(seconds=hold)
