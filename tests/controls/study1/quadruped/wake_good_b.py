"""Control (correct): it pushes up in stages as the LEDs grow warmer and brighter, then looks around by turning
on the spot, right first."""


def wake(stages: int = 3, color: str = "orange", turn: float = 0.6):
    """Rise from lying in `stages` stages as the LEDs brighten, then turn right, left and back to look around."""
    wait(seconds=0.8)
    for i in range(stages):
        set_leds(color=color, brightness=0.3 * (i + 1) + 0.1)
        set_body_pose(height=-0.35 + 0.35 * (i + 1) / stages, speed_scale=0.35)
        wait(seconds=0.3)
    rotate(angle=-turn, speed=0.8)
    rotate(angle=2 * turn, speed=0.8)
    rotate(angle=-turn, speed=0.8)
