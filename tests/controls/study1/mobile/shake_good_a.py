"""Control (correct): one shake, left-right-centre."""


def shake(angle: float = 0.6, speed: float = 2.0):
    """Turn the head left, across to the right, and back to centre."""
    pan_head(angle=angle, speed=speed)
    pan_head(angle=-angle, speed=speed)
    pan_head(angle=0.0, speed=speed)
