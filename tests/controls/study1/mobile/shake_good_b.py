"""Control (correct): a small, brisk shake starting to the right: right-left-right-left, then centre."""


def shake(angle: float = 0.35, speed: float = 2.8, swings: int = 2):
    """Pan right and left `swings` times with small, quick swings, then face ahead."""
    for i in range(swings):
        pan_head(angle=-angle, speed=speed)
        pan_head(angle=angle, speed=speed)
    look_forward(speed=speed)
