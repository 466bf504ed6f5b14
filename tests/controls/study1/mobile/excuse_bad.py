"""Control (wrong): never asks; it just tries to squeeze by the person on the right."""


def excuse(side: float = -0.55, speed: float = 0.4):
    """Drive past the person along the right-hand side of the corridor."""
    navigate_to(x=1.5, y=side, speed=speed)
    navigate_to(x=4.5, y=side, speed=speed)
    navigate_to(x=5.5, y=0.0, speed=speed)
