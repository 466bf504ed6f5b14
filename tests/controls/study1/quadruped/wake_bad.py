"""Control (wrong): it stands up and looks around, but the LEDs never come on (eyes shut)."""


def wake(rise_scale: float = 0.3, look: float = 0.4):
    """Stand up slowly and look to each side; the LEDs stay off."""
    stand(speed_scale=rise_scale)
    set_body_pose(yaw=look, speed_scale=0.5)
    set_body_pose(yaw=-look, speed_scale=0.5)
    set_body_pose(yaw=0.0, speed_scale=0.5)
