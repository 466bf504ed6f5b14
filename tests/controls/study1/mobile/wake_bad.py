"""Control (wrong): the robot lifts its head and looks around, but its light never comes on (eyes shut)."""


def wake(lift_speed: float = 0.3, look: float = 0.6):
    """Raise the head slowly and look left and right; the light stays off."""
    tilt_head(angle=0.0, speed=lift_speed)
    pan_head(angle=look, speed=1.0)
    pan_head(angle=-look, speed=1.0)
    look_forward(speed=1.0)
