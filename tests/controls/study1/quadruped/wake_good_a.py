"""Control (correct): still lying, the LEDs come up slowly over about 2.5 s; then it stands up slowly in one
go and twists to look left and right."""


def wake(ramp_time: float = 2.5, rise_scale: float = 0.3, look: float = 0.4):
    """Brighten the LEDs over `ramp_time` s while lying, stand up slowly, look to each side, face ahead."""
    for i in range(10):
        set_leds(color="white", brightness=(i + 1) / 10)
        wait(seconds=ramp_time / 10)
    stand(speed_scale=rise_scale)
    set_body_pose(yaw=look, speed_scale=0.5)
    set_body_pose(yaw=-look, speed_scale=0.5)
    set_body_pose(yaw=0.0, speed_scale=0.5)
