"""Oracle animator: Shake (mobile robot).

The head pans left and right twice around straight ahead, each swing a little smaller than the
last, then comes back to centre: a person shaking their head "no".
"""


def swing(angle: float = 0.5, speed: float = 2.0):
    """Pan the head to `angle` on the left, then to `angle` on the right."""
    pan_head(angle=angle, speed=speed)
    pan_head(angle=-angle, speed=speed)


def shake(shake_angle: float = 0.5, shake_speed: float = 2.2, times: int = 2, decay: float = 0.8):
    """Shake the head: pan left-right `times` times (each swing `decay` times the last), then face forward."""
    look_forward(speed=1.5)
    angle = shake_angle
    for i in range(times):
        swing(angle=angle, speed=shake_speed)
        angle = angle * decay
    pan_head(angle=0.0, speed=shake_speed * 0.6)
