"""Control (wrong): drives to where the person was standing at the start, and stays there."""


def follow(start_x: float = 1.3, start_y: float = 0.0, linger: float = 12.0):
    """Wait a moment, drive to where the person started, and wait there."""
    wait(seconds=2.0)
    navigate_to(x=start_x, y=start_y, speed=0.5)
    wait(seconds=linger)
