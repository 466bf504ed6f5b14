"""Control (correct): the head comes up in stages as a warm light grows; it looks around by turning its base."""


def wake(stages: int = 4, color: str = "yellow", turn: float = 0.5, sleep_tilt: float = 0.7):
    """Raise the head from `sleep_tilt` in `stages` steps while the light brightens, then turn to look around."""
    wait(seconds=0.8)
    for i in range(stages):
        set_light(color=color, pattern="solid", brightness=0.25 * (i + 1))
        tilt_head(angle=sleep_tilt * (stages - 1 - i) / stages, speed=0.4)
        wait(seconds=0.2)
    rotate(angle=-turn, speed=0.8)
    rotate(angle=2 * turn, speed=0.8)
    rotate(angle=-turn, speed=0.8)
