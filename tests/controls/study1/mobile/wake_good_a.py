"""Control (correct): from sleep, the eyes (light) open slowly first, then the head lifts slowly and looks about."""


def wake(ramp_time: float = 2.0, lift_speed: float = 0.3, look: float = 0.6):
    """Brighten the light over `ramp_time` s, raise the head slowly, look left and right, face ahead."""
    for i in range(10):
        set_light(color="white", brightness=(i + 1) / 10)
        wait(seconds=ramp_time / 10)
    tilt_head(angle=0.0, speed=lift_speed)
    pan_head(angle=look, speed=1.2)
    pan_head(angle=-look, speed=1.2)
    look_forward(speed=1.2)
